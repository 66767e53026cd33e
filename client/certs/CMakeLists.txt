# hopsweep_certs: the CAs and identity folders of a secured domain (`hopsweep certs`: client/commands/certs_command.cc, and the
# throw-away identities of `hopsweep run --secure`), made with OpenSSL's library.
add_library(hopsweep_certs
  authority.cc
  documents.cc
  pki.cc
  revocation.cc
  throwaway.cc
)
target_include_directories(hopsweep_certs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_certs
  PUBLIC hopsweep_dds hopsweep_model OpenSSL::Crypto
  PRIVATE hopsweep_warnings)
