# The `hopsweep` command line: cli/ (the command table and the runner), output/ (tables, JSON,
# progress), commands/ (one file per command), remote/ (the coordinator's control topic and the
# local workers of `run`), report/ (the HTML report), analysis/ (optima and fits), plot/
# (figures). programs/ holds the thin mains.
#
# One command for the user, several programs behind it, each linking only what its commands
# need (cli/command_table.cc says which command runs where; docs/architecture.md, "Programs"):
#   hopsweep           sample, optimum, curve, plan, --help: the science core and specs
#   hopsweep-results   query --db, list --db, export: + SQLite (a database read directly)
#   hopsweep-sweeps    submit, watch, status, list, cancel, query, run, certs: + Fast DDS, SQLite, OpenSSL
#   hopsweep-analysis  optimum ID, errors, fit, plot, report, predict: + SQLite, SuiteSparse, PLplot
#   hopsweep-serve     serve: the web dashboard (client/serve/) + cpp-httplib
add_subdirectory(analysis)
if(HOPSWEEP_WITH_PLOTS)
  add_subdirectory(plot)
endif()
if(HOPSWEEP_WITH_SECURITY)
  add_subdirectory(certs)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  add_subdirectory(serve)
endif()

# The runner, the command table and the output formats every program uses.
add_library(hopsweep_cli
  cli/command_table.cc
  cli/dds_options.cc
  cli/programs.cc
  cli/runner.cc
  output/html_escape.cc
  output/report.cc
  output/result_printer.cc
  output/sample_report.cc
)
target_include_directories(hopsweep_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_cli
  PUBLIC hopsweep_model CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE hopsweep_warnings)

add_library(hopsweep_core_commands
  commands/core_commands.cc
  commands/curve_command.cc
  commands/optimum_command.cc
  commands/plan_command.cc
  commands/robot_options.cc
  commands/sample_command.cc
)
target_link_libraries(hopsweep_core_commands
  PUBLIC hopsweep_cli hopsweep_model hopsweep_spec PRIVATE hopsweep_warnings)

# A results database read directly (query --db, list --db, the report's samples.csv).
add_library(hopsweep_stored_commands
  commands/export_command.cc
  commands/stored_commands.cc
  commands/stored_rows.cc
  commands/stored_sweep.cc
)
target_link_libraries(hopsweep_stored_commands
  PUBLIC hopsweep_cli hopsweep_store PRIVATE hopsweep_warnings)

if(HOPSWEEP_WITH_DDS)
  add_library(hopsweep_sweep_commands
    commands/run_command.cc
    commands/sweep_command_list.cc
    commands/sweep_commands.cc
    output/progress_bar.cc
    remote/control_client.cc
    remote/local_workers.cc
  )
  target_link_libraries(hopsweep_sweep_commands
    PUBLIC hopsweep_cli hopsweep_stored_commands hopsweep_spec hopsweep_coordinator hopsweep_dds
    PRIVATE hopsweep_warnings)
  if(HOPSWEEP_WITH_SECURITY)
    target_sources(hopsweep_sweep_commands PRIVATE commands/certs_command.cc)
    target_link_libraries(hopsweep_sweep_commands PUBLIC hopsweep_certs)
  endif()
  # `certs` and `run --secure` exist only with the security part.
  target_compile_definitions(hopsweep_sweep_commands PRIVATE
    HOPSWEEP_WITH_SECURITY=$<BOOL:${HOPSWEEP_WITH_SECURITY}>)
endif()

add_library(hopsweep_analysis_commands
  commands/analysis_command_list.cc
  commands/error_rows.cc
  commands/errors_command.cc
  commands/fit_command.cc
  commands/predict_command.cc
  commands/stored_optima_command.cc
)
target_link_libraries(hopsweep_analysis_commands
  PUBLIC hopsweep_core_commands hopsweep_stored_commands hopsweep_analysis
  PRIVATE hopsweep_warnings)
# `plot` and `report` exist only with the plots part.
if(HOPSWEEP_WITH_PLOTS)
  target_sources(hopsweep_analysis_commands PRIVATE
    commands/plot_command.cc
    commands/report_command.cc
    report/figures.cc
    report/html.cc
    report/report_data.cc
    report/tables.cc
  )
  target_link_libraries(hopsweep_analysis_commands PUBLIC hopsweep_plot)
endif()
target_compile_definitions(hopsweep_analysis_commands PRIVATE
  HOPSWEEP_WITH_PLOTS=$<BOOL:${HOPSWEEP_WITH_PLOTS}>)

# Every command in one process: RunCli (cli/cli.h), for tests and for programs that embed the
# whole command line (built with every part).
if(HOPSWEEP_WITH_DDS)
  add_library(hopsweep_client programs/all_commands.cc)
  target_link_libraries(hopsweep_client
    PUBLIC hopsweep_core_commands hopsweep_sweep_commands hopsweep_analysis_commands
    PRIVATE hopsweep_warnings)
endif()

add_executable(hopsweep programs/hopsweep_main.cc)
target_link_libraries(hopsweep PRIVATE hopsweep_core_commands hopsweep_warnings)
# The C++ runtime linked in: loading and relocating libstdc++.so is the largest part of a short
# command's start (docs/benchmarks.md). The front end's libraries load no shared libstdc++
# (toml++ is compiled into hopsweep_spec, SUNDIALS is static), so there is one runtime.
target_link_options(hopsweep PRIVATE -static-libstdc++ -static-libgcc)
add_executable(hopsweep-analysis programs/analysis_main.cc)
target_link_libraries(hopsweep-analysis PRIVATE hopsweep_analysis_commands hopsweep_warnings)
# Building the front end builds the programs it hands commands to (those of the parts built; a
# command whose program is not built says so when run).
add_executable(hopsweep-results programs/results_main.cc)
target_link_libraries(hopsweep-results PRIVATE hopsweep_stored_commands hopsweep_warnings)
add_dependencies(hopsweep hopsweep-results hopsweep-analysis)
if(HOPSWEEP_WITH_DDS)
  add_executable(hopsweep-sweeps programs/sweeps_main.cc)
  target_link_libraries(hopsweep-sweeps PRIVATE hopsweep_sweep_commands hopsweep_warnings)
  add_dependencies(hopsweep hopsweep-sweeps)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  add_executable(hopsweep-serve programs/serve_main.cc)
  target_link_libraries(hopsweep-serve PRIVATE hopsweep_serve hopsweep_warnings)
  add_dependencies(hopsweep hopsweep-serve)
endif()
