# coordinator/: the coordinator (scheduling, leases, DDS edge, main) on core/spec and core/store
# (and core/design, to check a design it is asked to record).
# hopsweep_coordinator: scheduling, leases and recording (scheduler.cc, testable without DDS),
# the DDS edge and the process around them.
add_library(hopsweep_coordinator
  buffer_pool.cc
  coordinator.cc
  dds_edge.cc
  query_pool.cc
  quotas.cc
  scheduler.cc
  scheduler_results.cc
  scheduler_verify.cc
)
target_include_directories(hopsweep_coordinator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_coordinator
  PUBLIC hopsweep_spec hopsweep_store hopsweep_dds PRIVATE hopsweep_design_spec hopsweep_warnings)

add_executable(hopsweep-coordinator main.cc)
target_link_libraries(hopsweep-coordinator PRIVATE hopsweep_coordinator CLI11::CLI11 hopsweep_warnings)
