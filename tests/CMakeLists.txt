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
hopsweep_add_test(core/model/apex_stability LIBS hopsweep_model)
hopsweep_add_test(core/model/pitch LIBS hopsweep_model)
hopsweep_add_test(core/model/stable_optimum LIBS hopsweep_model)
hopsweep_add_test(core/model/sample_fields LIBS hopsweep_model)
hopsweep_add_test(core/model/param_fields LIBS hopsweep_model)
hopsweep_add_test(core/protocol/states LIBS hopsweep_protocol)
hopsweep_add_test(core/protocol/sample_block LIBS hopsweep_protocol)
hopsweep_add_test(idl/wire LIBS hopsweep_dds)
hopsweep_add_test(idl/identity LIBS hopsweep_dds)
hopsweep_add_test(idl/writer_identities LIBS hopsweep_dds)
hopsweep_add_test(client/certs/authority LIBS hopsweep_certs)
hopsweep_add_test(client/cli/cli LIBS hopsweep_client)
hopsweep_add_test(worker/job_runner LIBS hopsweep_worker)
hopsweep_add_test(worker/worker_core LIBS hopsweep_worker)
hopsweep_add_test(worker/crash_journal LIBS hopsweep_worker)
hopsweep_add_test(client/analysis/least_squares LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fits LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/surface_fit LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/fit_file LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/cell_optima LIBS hopsweep_analysis)
hopsweep_add_test(client/analysis/error_table LIBS hopsweep_analysis)
hopsweep_add_test(client/commands/predict_command LIBS hopsweep_client)
hopsweep_add_test(client/plot/plot LIBS hopsweep_plot)
hopsweep_add_test(client/plot/legend_place LIBS hopsweep_plot)
hopsweep_add_test(client/plot/figure_builders LIBS hopsweep_plot)
hopsweep_add_test(client/commands/report_command LIBS hopsweep_client)
hopsweep_add_test(client/commands/sample_command LIBS hopsweep_client)
hopsweep_add_test(client/commands/optimum_command LIBS hopsweep_client)
# The front end's own commands load only the science core; the others reach their programs.
add_test(NAME Cli.FrontEndLoadsOnlyWhatItsCommandsNeed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/client/front_end_test.sh $<TARGET_FILE:hopsweep> ${PROJECT_SOURCE_DIR})
hopsweep_add_test(client/serve/routes LIBS hopsweep_serve)
hopsweep_add_test(client/serve/request_params LIBS hopsweep_serve)
hopsweep_add_test(client/serve/plot_panels LIBS hopsweep_serve)
hopsweep_add_test(client/serve/dashboard LIBS hopsweep_serve)
hopsweep_add_test(core/spec/sweep_spec LIBS hopsweep_spec)
hopsweep_add_test(core/spec/point_key LIBS hopsweep_spec)
hopsweep_add_test(core/store/results_store LIBS hopsweep_store hopsweep_spec)
hopsweep_add_test(core/store/where_filter LIBS hopsweep_store)
hopsweep_add_test(coordinator/buffer_pool LIBS hopsweep_coordinator)
hopsweep_add_test(coordinator/scheduler LIBS hopsweep_coordinator)

# Integration and fault tests: real processes, real DDS, a real database, each in a private
# network namespace (needs root, as on CI) and on a DDS domain of its own.
set(HOPSWEEP_IT_ENV
  HOPSWEEP=$<TARGET_FILE:hopsweep>
  HOPSWEEP_COORDINATOR=$<TARGET_FILE:hopsweep-coordinator>
  HOPSWEEP_WORKER=$<TARGET_FILE:hopsweep-worker>
  HOPSWEEP_INJECT=$<TARGET_FILE:hopsweep_inject>
  HOPSWEEP_UNCHECKED_COORDINATOR=$<TARGET_FILE:hopsweep_unchecked_coordinator>
  HOPSWEEP_POISON_WORKER=$<TARGET_FILE:hopsweep_poison_worker>
  HOPSWEEP_SQLITE_EXTENSION=$<TARGET_FILE:hopsweep_sqlite>
  HOPSWEEP_SOURCE_DIR=${PROJECT_SOURCE_DIR})
add_executable(hopsweep_inject integration/inject.cc integration/inject_roles.cc integration/inject_insiders.cc)
target_include_directories(hopsweep_inject PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_inject PRIVATE hopsweep_dds hopsweep_protocol hopsweep_model hopsweep_spec hopsweep_warnings)
add_executable(hopsweep_unchecked_coordinator integration/unchecked_coordinator.cc)
target_link_libraries(hopsweep_unchecked_coordinator PRIVATE hopsweep_coordinator hopsweep_warnings)
add_executable(hopsweep_poison_worker integration/poison_worker.cc)
target_link_libraries(hopsweep_poison_worker PRIVATE hopsweep_worker hopsweep_warnings)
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
hopsweep_add_integration_test(secure_multihost 61)
hopsweep_add_integration_test(secure_roles 63)
hopsweep_add_integration_test(secure_intruders 65)
hopsweep_add_integration_test(fault_combo 71)  # 72: its fault-free run
hopsweep_add_integration_test(poison_job 73)
hopsweep_add_integration_test(secure_insiders 75)
hopsweep_add_integration_test(k8s_profile 43)  # its discovery server serves domain 0 in the namespace

# Workers started by a real one-node Slurm cluster the test starts itself. Slurm's daemons
# cannot run inside `unshare -n` (/work/shared/TOOLCHAIN.md), so this one runs in the machine's
# own network namespace: the daemons bind to 127.0.0.1 only, and every hopsweep process keeps
# to the loopback-only profile on a DDS domain of this test (41, and 42 for its fault-free
# run). Exit code 77 (Slurm cannot run here, with the reason printed) counts as skipped.
add_test(NAME integration.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/slurm_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration.slurm PROPERTIES
  ENVIRONMENT "${HOPSWEEP_IT_ENV};HOPSWEEP_DOMAIN=41" TIMEOUT 900 SKIP_RETURN_CODE 77)

# deploy/k8s and deploy/container, as far as they can be checked with no cluster or container
# engine: rendered (kubectl kustomize, or k8s_check.py's subset), references resolved, the image
# layout installed from this build, the runtime stage's packages known to apt.
add_test(NAME deploy.k8s_render
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deploy/k8s_render_test.sh ${PROJECT_BINARY_DIR})
hopsweep_add_integration_test(serve 29)
# 37: the benchmarks' scripts take 31, 33 and 35.
hopsweep_add_integration_test(stability 37)

if(HOPSWEEP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
