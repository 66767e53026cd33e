# worker/: the worker process library (job runner, DDS node) on top of core/model, the pure
# science core, and the hopsweep-worker program.

add_library(hopsweep_worker
  crash_journal.cc
  job_runner.cc
  worker_core.cc
  worker_node.cc
)
target_include_directories(hopsweep_worker PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hopsweep_worker PRIVATE HOPSWEEP_BUILD_VERSION="${HOPSWEEP_BUILD_VERSION}")
target_link_libraries(hopsweep_worker PUBLIC hopsweep_model hopsweep_spec hopsweep_protocol hopsweep_dds PRIVATE hopsweep_warnings)

add_executable(hopsweep-worker main.cc)
target_link_libraries(hopsweep-worker PRIVATE hopsweep_worker CLI11::CLI11 hopsweep_warnings)
