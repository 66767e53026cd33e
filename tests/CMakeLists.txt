find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per unit, mirroring the source tree: hopsweep_add_test(core/model/params).
# Tests that need example files or the build's programs find them through these.
set(HOPSWEEP_TEST_DEFINES HOPSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(hopsweep_add_test path)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  string(REPLACE "/" "_" name "${path}")
  add_executable(${name}_test ${path}_test.cc)
  target_include_directories(${name}_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name}_test PRIVATE ${HOPSWEEP_TEST_DEFINES})
  target_link_libraries(${name}_test PRIVATE ${ARG_LIBS} GTest::gtest_main hopsweep_warnings)
  gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
endfunction()

hopsweep_add_test(core/model/params LIBS hopsweep_model)
hopsweep_add_test(core/model/stance_dynamics LIBS hopsweep_model)
hopsweep_add_test(core/model/stance_integrator LIBS hopsweep_model)
hopsweep_add_test(core/model/gait_solver LIBS hopsweep_model)
hopsweep_add_test(core/model/sample LIBS hopsweep_model)
hopsweep_add_test(core/model/analytic LIBS hopsweep_model)
hopsweep_add_test(core/model/optimum LIBS hopsweep_model)
hopsweep_add_test(core/model/warm_start LIBS hopsweep_model)
hopsweep_add_test(client/cli LIBS hopsweep_client)
hopsweep_add_test(worker/job_runner LIBS hopsweep_worker)
hopsweep_add_test(client/analysis/least_squares LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fits LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/surface_fit LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fit_file LIBS hopsweep_analysis)
hopsweep_add_test(client/predict_command LIBS hopsweep_client)
hopsweep_add_test(client/plot/plot LIBS hopsweep_plot)
hopsweep_add_test(client/report_command LIBS hopsweep_client)
hopsweep_add_test(client/serve/routes LIBS hopsweep_serve)
hopsweep_add_test(client/serve/request_params LIBS hopsweep_serve)
hopsweep_add_test(client/serve/plot_panels LIBS hopsweep_serve)
hopsweep_add_test(client/serve/dashboard LIBS hopsweep_serve)
hopsweep_add_test(core/spec/sweep_spec LIBS hopsweep_spec)
hopsweep_add_test(core/spec/point_key LIBS hopsweep_spec)
hopsweep_add_test(core/store/results_store LIBS hopsweep_store hopsweep_spec)
hopsweep_add_test(core/store/row_source_table LIBS hopsweep_store)
hopsweep_add_test(core/store/where_filter LIBS hopsweep_store)
hopsweep_add_test(coordinator/scheduler LIBS hopsweep_coordinator)

# Integration and fault tests: real processes, real DDS, a real database, each in a private
# network namespace (needs root, as on CI) and on a DDS domain of its own.
set(HOPSWEEP_IT_ENV
  HOPSWEEP=$<TARGET_FILE:hopsweep>
  HOPSWEEP_COORDINATOR=$<TARGET_FILE:hopsweep-coordinator>
  HOPSWEEP_WORKER=$<TARGET_FILE:hopsweep-worker>
  HOPSWEEP_INJECT=$<TARGET_FILE:hopsweep_inject>
  HOPSWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR})
add_executable(hopsweep_inject integration/inject.cc)
target_include_directories(hopsweep_inject PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_inject PRIVATE hopsweep_dds hopsweep_model hopsweep_warnings)
function(hopsweep_add_integration_test name domain)
  add_test(NAME integration.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/in-netns.sh
            ${CMAKE_CURRENT_SOURCE_DIR}/integration/${name}_test.sh)
  set_tests_properties(integration.${name} PROPERTIES
    ENVIRONMENT "${HOPSWEEP_IT_ENV};HOPSWEEP_DOMAIN=${domain}" TIMEOUT 600)
endfunction()
hopsweep_add_integration_test(run 11)
hopsweep_add_integration_test(kill_worker 13)
hopsweep_add_integration_test(kill_coordinator 15)
hopsweep_add_integration_test(pause_worker 17)
hopsweep_add_integration_test(bad_spec 19)
hopsweep_add_integration_test(malformed 21)
hopsweep_add_integration_test(client 23)
hopsweep_add_integration_test(multihost 25)
hopsweep_add_integration_test(disk_full 27)
hopsweep_add_integration_test(serve 29)

if(HOPSWEEP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
