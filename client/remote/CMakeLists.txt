# hopsweep_remote: the client of the coordinator's control topic (submit, watch, status, list,
# cancel, query over DDS) and the worker processes `hopsweep run` starts and stops.
add_library(hopsweep_remote
  control_client.cc
  local_workers.cc
)
target_include_directories(hopsweep_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_remote PUBLIC hopsweep_dds hopsweep_protocol PRIVATE hopsweep_warnings)
