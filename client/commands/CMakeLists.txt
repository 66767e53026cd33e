# hopsweep_commands: one file per command. Each turns its flags into the typed options of a lower
# layer, makes one call, and prints the result; command_table.inc lists them all, one line each.
# One library for every program: a program's table names only the commands it runs
# (command_table.h), so only their objects (and, with --as-needed, their shared libraries) are
# linked in.
add_library(hopsweep_commands
  curve_command.cc
  design_command.cc
  errors_command.cc
  export_command.cc
  invalidate_command.cc
  fit_command.cc
  optimum_command.cc
  plan_command.cc
  predict_command.cc
  robot_options.cc
  sample_command.cc
  stored_commands.cc
  stored_optima_command.cc
  stored_rows.cc
  stored_sweep.cc
)
target_include_directories(hopsweep_commands PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_commands
  PUBLIC hopsweep_cli hopsweep_output hopsweep_analysis hopsweep_design hopsweep_model hopsweep_spec hopsweep_store
  PRIVATE hopsweep_netcdf hopsweep_warnings)
# `plot` and `report` exist only with the plots part.
if(HOPSWEEP_WITH_PLOTS)
  target_sources(hopsweep_commands PRIVATE plot_command.cc report_command.cc)
  target_link_libraries(hopsweep_commands PUBLIC hopsweep_design_figures hopsweep_plot hopsweep_report)
endif()
# The commands over DDS, and `run` with its embedded coordinator.
if(HOPSWEEP_WITH_DDS)
  target_sources(hopsweep_commands PRIVATE run_command.cc sweep_commands.cc)
  target_link_libraries(hopsweep_commands PUBLIC hopsweep_remote hopsweep_coordinator hopsweep_dds)
endif()
# `certs` and `run --secure` exist only with the security part.
if(HOPSWEEP_WITH_SECURITY)
  target_sources(hopsweep_commands PRIVATE certs_command.cc)
  target_link_libraries(hopsweep_commands PUBLIC hopsweep_certs)
endif()
if(HOPSWEEP_WITH_DASHBOARD)
  target_sources(hopsweep_commands PRIVATE serve_command.cc)
  target_link_libraries(hopsweep_commands PUBLIC hopsweep_serve)
endif()
# The parts built, for the command table (command_table.inc) the programs compile.
target_compile_definitions(hopsweep_commands PUBLIC
  HOPSWEEP_WITH_DDS=$<BOOL:${HOPSWEEP_WITH_DDS}> HOPSWEEP_WITH_PLOTS=$<BOOL:${HOPSWEEP_WITH_PLOTS}>
  HOPSWEEP_WITH_SECURITY=$<BOOL:${HOPSWEEP_WITH_SECURITY}> HOPSWEEP_WITH_DASHBOARD=$<BOOL:${HOPSWEEP_WITH_DASHBOARD}>)
