# hopsweep_spec: sweep specs (TOML), their lazy grids, content keys and the cut into jobs.
# Shared by the coordinator (which schedules jobs) and the worker (which expands them).
find_package(tomlplusplus REQUIRED)
add_library(hopsweep_spec
  axis_values.cc
  job_plan.cc
  point_cursor.cc
  point_decoding.cc
  point_key.cc
  spec_validation.cc
  sweep_spec.cc
  verify_pick.cc
)
target_include_directories(hopsweep_spec PUBLIC ${PROJECT_SOURCE_DIR})
# toml++ compiled in (header-only) rather than linked: a program that reads specs then loads no
# libtomlplusplus, and through it no shared libstdc++ (the `hopsweep` front end links libstdc++
# statically to start fast: client/CMakeLists.txt, docs/benchmarks.md).
get_target_property(HOPSWEEP_TOMLPP_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(hopsweep_spec SYSTEM PRIVATE ${HOPSWEEP_TOMLPP_INCLUDE})
target_compile_definitions(hopsweep_spec PRIVATE TOML_HEADER_ONLY=1)
target_link_libraries(hopsweep_spec PUBLIC hopsweep_model PRIVATE hopsweep_warnings)
