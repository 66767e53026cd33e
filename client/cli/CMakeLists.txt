# hopsweep_cli: the command table (which command runs in which program), the runner every
# program's main calls, the DDS flags the programs share, and finding the sibling programs.
add_library(hopsweep_cli
  command_table.cc
  dds_options.cc
  programs.cc
  runner.cc
)
target_include_directories(hopsweep_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_cli
  PUBLIC hopsweep_output hopsweep_model CLI11::CLI11 PRIVATE hopsweep_warnings)
