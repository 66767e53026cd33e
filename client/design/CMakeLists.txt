# hopsweep_design: optimising a robot's design (client-side search, docs/design.md). Each
# evaluation is the per-cell optimum search of an adaptive sweep; the search is nlopt's.
# Below commands/: typed spec in, typed run out; no flags, no printing but its one codec.
find_package(NLopt REQUIRED)
add_library(hopsweep_design
  design_json.cc
  design_search.cc
  design_table.cc
  evaluation.cc
  fleet_evaluator.cc
  local_evaluator.cc
  stored_design.cc
  stored_evaluation.cc
)
target_include_directories(hopsweep_design PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_design
  PUBLIC hopsweep_design_spec hopsweep_model hopsweep_store nlohmann_json::nlohmann_json PRIVATE NLopt::nlopt hopsweep_warnings)
# A stored design's figures' data (the plots' plain structs), for `plot`, `report` and the
# dashboard: only with the plots part, above client/plot.
if(HOPSWEEP_WITH_PLOTS)
  add_library(hopsweep_design_figures design_figure_data.cc)
  target_link_libraries(hopsweep_design_figures PUBLIC hopsweep_design hopsweep_plot PRIVATE hopsweep_warnings)
endif()
