# The programs: thin mains over hopsweep_commands, each naming the commands it runs in-process.
# --as-needed: a program records only the shared libraries its own commands use, so that the
# front end's `sample` loads neither Fast DDS nor PLplot (tests/client/front_end_test.sh).
function(hopsweep_program name main)
  add_executable(${name} ${main})
  target_link_libraries(${name} PRIVATE hopsweep_commands hopsweep_warnings)
  target_link_options(${name} PRIVATE -Wl,--as-needed)
  # In build/client/, where scripts, tests and FindProgram's build-tree layout look for them.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
endfunction()

hopsweep_program(hopsweep hopsweep_main.cc)
# The C++ runtime linked in: loading and relocating libstdc++.so is the largest part of a short
# command's start (docs/benchmarks.md). The front end's libraries load no shared libstdc++
# (toml++ is compiled into hopsweep_spec, SUNDIALS is static), so there is one runtime.
target_link_options(hopsweep PRIVATE -static-libstdc++ -static-libgcc)
hopsweep_program(hopsweep-analysis analysis_main.cc)
hopsweep_program(hopsweep-results results_main.cc)
# Building the front end builds the programs it hands commands to (those of the parts built; a
# command whose program is not built says so when run).
add_dependencies(hopsweep hopsweep-results hopsweep-analysis)
if(HOPSWEEP_WITH_DDS)
  hopsweep_program(hopsweep-sweeps sweeps_main.cc)
  add_dependencies(hopsweep hopsweep-sweeps)
  # Every command in one process: RunCli (cli/cli.h), for tests and for programs that embed the
  # whole command line.
  add_library(hopsweep_client all_commands.cc)
  target_link_libraries(hopsweep_client PUBLIC hopsweep_commands PRIVATE hopsweep_warnings)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  hopsweep_program(hopsweep-serve serve_main.cc)
  add_dependencies(hopsweep hopsweep-serve)
endif()
