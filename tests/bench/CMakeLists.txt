find_package(benchmark REQUIRED)

# Speed targets live here, never in timed unit tests. Run: build/tests/bench/model_bench
add_executable(model_bench model_bench.cc)
target_include_directories(model_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(model_bench PRIVATE hopsweep_model benchmark::benchmark hopsweep_warnings)

# Every output bit of the warm lines, cold samples and two optima: diff two builds' output
# (docs/benchmarks.md). build/tests/bench/model_digest
add_executable(model_digest model_digest.cc)
target_include_directories(model_digest PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(model_digest PRIVATE hopsweep_model hopsweep_warnings)

add_executable(inprocess_sweep inprocess_sweep.cc)
target_include_directories(inprocess_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(inprocess_sweep PRIVATE hopsweep_worker hopsweep_warnings)

add_executable(scheduler_bench scheduler_bench.cc)
target_include_directories(scheduler_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scheduler_bench PRIVATE hopsweep_coordinator hopsweep_warnings)

# Correction-surface solvers (SPQR vs Eigen SparseQR vs CHOLMOD normal equations): build/tests/bench/fit_bench
add_executable(fit_bench fit_bench.cc)
target_include_directories(fit_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fit_bench PRIVATE hopsweep_analysis hopsweep_warnings)

# Adaptive optimum search vs a theta0 grid at the same accuracy: build/tests/bench/adaptive_bench
add_executable(adaptive_bench adaptive_bench.cc)
target_include_directories(adaptive_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(adaptive_bench PRIVATE hopsweep_analysis hopsweep_model hopsweep_warnings)

# Capacity of one coordinator fed by simulated workers over real DDS: build/tests/bench/ingest_bench
add_executable(ingest_bench ingest_bench.cc ingest/coordinator_process.cc ingest/simulated_fleet.cc)
target_include_directories(ingest_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ingest_bench PRIVATE HOPSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ingest_bench PRIVATE hopsweep_worker hopsweep_store CLI11::CLI11 hopsweep_warnings)
add_dependencies(ingest_bench hopsweep-coordinator)

# Issue 14's tables (docs/validation.md §8-9) and the eigenvalue's cost workload:
# build/tests/bench/stability_report paper|seyfarth|convergence|checks|cost on|off [cold]
add_executable(stability_report stability_report.cc)
target_include_directories(stability_report PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(stability_report PRIVATE hopsweep_model Boost::headers hopsweep_warnings)
