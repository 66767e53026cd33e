# hopsweep_certs: the CAs and identity folders of a secured domain (`hopsweep certs`, and the
# throw-away identities of `hopsweep run --secure`), made with OpenSSL's library.
find_package(OpenSSL REQUIRED)
add_library(hopsweep_certs
  authority.cc
  certs_command.cc
  documents.cc
  pki.cc
  throwaway.cc
)
target_include_directories(hopsweep_certs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_certs
  PUBLIC hopsweep_dds hopsweep_model OpenSSL::Crypto CLI11::CLI11
  PRIVATE hopsweep_warnings)
