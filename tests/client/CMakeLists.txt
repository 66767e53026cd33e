hopsweep_add_test(client/certs/authority LIBS hopsweep_certs)
hopsweep_add_test(client/certs/revocation LIBS hopsweep_certs)
hopsweep_add_test(client/cli/cli LIBS hopsweep_client)
hopsweep_add_test(client/output/html_table LIBS hopsweep_output)
hopsweep_add_test(client/analysis/least_squares LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fits LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/surface_fit LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fit_file LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/cell_optima LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/error_table LIBS hopsweep_analysis)
hopsweep_add_test(client/commands/predict_command LIBS hopsweep_client)
hopsweep_add_test(client/plot/plot LIBS hopsweep_plot)
hopsweep_add_test(client/plot/legend_place LIBS hopsweep_plot)
hopsweep_add_test(client/plot/text_fit LIBS hopsweep_plot)
hopsweep_add_test(client/plot/figure_builders LIBS hopsweep_plot)
hopsweep_add_test(client/plot/design_figures LIBS hopsweep_plot)
hopsweep_add_test(client/commands/report_command LIBS hopsweep_client hopsweep_plot)
hopsweep_add_test(client/commands/sample_command LIBS hopsweep_client)
hopsweep_add_test(client/commands/optimum_command LIBS hopsweep_client)
hopsweep_add_test(client/commands/sweep_list LIBS hopsweep_client)
hopsweep_add_test(client/serve/routes LIBS hopsweep_serve)
hopsweep_add_test(client/serve/design_views LIBS hopsweep_serve hopsweep_coordinator hopsweep_worker)  # a design stored in-process
hopsweep_add_test(client/serve/request_params LIBS hopsweep_serve)
hopsweep_add_test(client/serve/plot_panels LIBS hopsweep_serve)
hopsweep_add_test(client/serve/curve_thinning LIBS hopsweep_serve)
hopsweep_add_test(client/serve/live_board LIBS hopsweep_serve)
hopsweep_add_test(client/serve/background_loop LIBS hopsweep_serve)
hopsweep_add_test(client/serve/dashboard LIBS hopsweep_serve hopsweep_client)  # compares with `query`

# The front end's own commands load only the science core; the others reach their programs
# (every part built: it lists and reaches every command).
if(HOPSWEEP_WITH_DDS AND HOPSWEEP_WITH_PLOTS AND HOPSWEEP_WITH_SECURITY AND HOPSWEEP_WITH_DASHBOARD)
  add_test(NAME Cli.FrontEndLoadsOnlyWhatItsCommandsNeed
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/front_end_test.sh $<TARGET_FILE:hopsweep> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Cli.FrontEndLoadsOnlyWhatItsCommandsNeed PROPERTIES LABELS unit)
endif()

# The client's folders include only the layers below them (client/CMakeLists.txt).
add_test(NAME client.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(client.layers PROPERTIES LABELS unit)
hopsweep_add_test(client/design/design_search LIBS hopsweep_design)
