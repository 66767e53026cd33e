# hopsweep_design: design specs ([design] over an adaptive sweep spec), parsed and validated in
# one place. The search over them (nlopt) and its evaluations live in client/design.
find_package(tomlplusplus REQUIRED)
add_library(hopsweep_design_spec design_spec.cc evaluation_spec.cc)
target_include_directories(hopsweep_design_spec PUBLIC ${PROJECT_SOURCE_DIR})
get_target_property(HOPSWEEP_TOMLPP_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(hopsweep_design_spec SYSTEM PRIVATE ${HOPSWEEP_TOMLPP_INCLUDE})
target_compile_definitions(hopsweep_design_spec PRIVATE TOML_HEADER_ONLY=1)
target_link_libraries(hopsweep_design_spec PUBLIC hopsweep_spec hopsweep_model PRIVATE hopsweep_warnings)
