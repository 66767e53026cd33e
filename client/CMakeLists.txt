# The `hopsweep` command line: cli/ (the command table and the runner), output/ (tables, JSON,
# progress), commands/ (one file per command), remote/ (the coordinator's control topic and the
# local workers of `run`), analysis/ (optima and fits), plot/ (figures). programs/ holds the
# thin mains.
add_subdirectory(analysis)
add_subdirectory(plot)
add_library(hopsweep_client
  cli/command_table.cc
  cli/programs.cc
  cli/runner.cc
  commands/analysis_command_list.cc
  commands/core_commands.cc
  commands/curve_command.cc
  commands/error_rows.cc
  commands/errors_command.cc
  commands/fit_command.cc
  commands/optimum_command.cc
  commands/plan_command.cc
  commands/plot_command.cc
  commands/predict_command.cc
  commands/report_command.cc
  commands/robot_options.cc
  commands/run_command.cc
  commands/sample_command.cc
  commands/stored_optima_command.cc
  commands/stored_rows.cc
  commands/stored_sweep.cc
  commands/sweep_command_list.cc
  commands/sweep_commands.cc
  output/progress_bar.cc
  output/report.cc
  output/result_printer.cc
  output/sample_report.cc
  programs/all_commands.cc
  report/figures.cc
  report/html.cc
  report/report_data.cc
  report/tables.cc
  remote/control_client.cc
  remote/local_workers.cc
)
target_include_directories(hopsweep_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_client
  PUBLIC hopsweep_model hopsweep_spec hopsweep_store hopsweep_coordinator hopsweep_dds hopsweep_analysis hopsweep_plot CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE hopsweep_warnings)

add_executable(hopsweep programs/hopsweep_main.cc)
target_link_libraries(hopsweep PRIVATE hopsweep_client hopsweep_warnings)
