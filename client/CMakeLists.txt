# hopsweep_client: the `hopsweep` command line (parsing, commands, reports); main.cc is thin.
add_subdirectory(analysis)
add_subdirectory(plot)
add_subdirectory(serve)
add_library(hopsweep_client
  analysis_commands.cc
  cli.cc
  control_client.cc
  curve_command.cc
  local_workers.cc
  optimum_command.cc
  optimum_surface_command.cc
  plan_command.cc
  plot_cell_heatmaps.cc
  plot_command.cc
  plot_curves.cc
  plot_fit_heatmaps.cc
  plot_heatmap_axes.cc
  plot_labels.cc
  plot_sweep_data.cc
  predict_command.cc
  progress_bar.cc
  report.cc
  report_command.cc
  result_printer.cc
  robot_options.cc
  run_command.cc
  sample_command.cc
  sample_report.cc
  sweep_commands.cc
)
target_include_directories(hopsweep_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_client
  PUBLIC hopsweep_model hopsweep_spec hopsweep_store hopsweep_coordinator hopsweep_dds hopsweep_analysis hopsweep_plot hopsweep_serve CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE hopsweep_warnings)

add_executable(hopsweep main.cc)
target_link_libraries(hopsweep PRIVATE hopsweep_client hopsweep_warnings)
