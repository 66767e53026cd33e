# hopsweep_dds: the DDS wire layer. The message types are generated from hopsweep.idl by
# fastddsgen into the build tree at build time (never committed); participant.cc is the one
# place a DDS participant is created, always from an XML profile (deploy/dds/), and wire.cc the
# one place plain messages (core/protocol) are converted to and from the generated types.
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(HOPSWEEP_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/idl)
set(HOPSWEEP_IDL_SOURCES
  ${HOPSWEEP_IDL_OUT}/hopsweep.cxx
  ${HOPSWEEP_IDL_OUT}/hopsweepPubSubTypes.cxx
  ${HOPSWEEP_IDL_OUT}/hopsweepTypeObject.cxx)
add_custom_command(
  OUTPUT ${HOPSWEEP_IDL_SOURCES}
  # fastddsgen needs its output folder to exist (else a Java NullPointerException).
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HOPSWEEP_IDL_OUT}
  COMMAND ${FASTDDSGEN} -typeobject -replace -cs -d ${HOPSWEEP_IDL_OUT}
          ${CMAKE_CURRENT_SOURCE_DIR}/hopsweep.idl
  COMMAND ${CMAKE_COMMAND} -DFILE=${HOPSWEEP_IDL_OUT}/hopsweep.cxx
          -P ${CMAKE_CURRENT_SOURCE_DIR}/drop_per_object_type_registration.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hopsweep.idl
          ${CMAKE_CURRENT_SOURCE_DIR}/drop_per_object_type_registration.cmake
  COMMENT "fastddsgen hopsweep.idl"
  VERBATIM)

# Generated code is not held to our warning flags.
add_library(hopsweep_idl_generated STATIC ${HOPSWEEP_IDL_SOURCES})
target_include_directories(hopsweep_idl_generated PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hopsweep_idl_generated PUBLIC fastrtps fastcdr)
set_target_properties(hopsweep_idl_generated PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(OpenSSL REQUIRED)
add_library(hopsweep_dds
  identity.cc
  participant.cc
  security_qos.cc
  wire.cc
  writer_identities.cc
)
target_include_directories(hopsweep_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hopsweep_dds PRIVATE
  HOPSWEEP_DEFAULT_PROFILE_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/hopsweep-local.xml")
target_link_libraries(hopsweep_dds PUBLIC hopsweep_idl_generated hopsweep_protocol OpenSSL::Crypto
  PRIVATE hopsweep_warnings)
