# hopsweep_protocol: the plain structs and enums that travel between processes (messages.h), their
# names at the edges (states.h), the packed column form of a batch's samples (sample_block.h),
# which travels and is stored as it is, and the typed bodies of the control replies with their
# one JSON codec (control_bodies.h). idl/ converts the messages to and from the DDS wire types.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(hopsweep_protocol
  control_bodies.cc
  sample_block.cc
  states.cc
)
target_include_directories(hopsweep_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_protocol PUBLIC hopsweep_model nlohmann_json::nlohmann_json PRIVATE PkgConfig::ZSTD hopsweep_warnings)
