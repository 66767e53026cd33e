# hopsweep_serve: `hopsweep serve`, the live web dashboard (docs/dashboard.md) on cpp-httplib
# (Debian libcpp-httplib-dev). Its JS lives in assets/ and is compiled in at build time
# (client/output/embed_files.cmake writes serve_assets.cc into the build tree; never committed);
# its stylesheet and page templates are client/output's, shared with the report.
# (cpp-httplib and toml++ are found by the top-level CMakeLists.txt.)

set(HOPSWEEP_SERVE_ASSETS
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/dashboard.js
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/explore.css
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/explore.js)
set(HOPSWEEP_SERVE_ASSETS_CC ${CMAKE_CURRENT_BINARY_DIR}/serve_assets.cc)
hopsweep_embed_files(${HOPSWEEP_SERVE_ASSETS_CC} client/serve/static_assets.h hopsweep::serve ${HOPSWEEP_SERVE_ASSETS})

add_library(hopsweep_serve
  api_handlers.cc
  background_loop.cc
  curve_thinning.cc
  dashboard.cc
  db_progress.cc
  design_views.cc
  explore_views.cc
  html_escape.cc
  html_pages.cc
  html_render.cc
  http_server.cc
  http_types.cc
  library_assets.cc
  live_board.cc
  live_progress.cc
  plot_panels.cc
  request_params.cc
  routes.cc
  sample_query.cc
  serve.cc
  server_limits.cc
  sse.cc
  static_assets.cc
  store_pool.cc
  sweep_json_views.cc
  sweep_views.cc
  views_cache.cc
  ${HOPSWEEP_SERVE_ASSETS_CC}
)
target_include_directories(hopsweep_serve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_serve
  PUBLIC hopsweep_analysis hopsweep_design hopsweep_design_figures hopsweep_plot hopsweep_report hopsweep_remote hopsweep_output hopsweep_store hopsweep_spec hopsweep_dds
         nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CPP_HTTPLIB tomlplusplus::tomlplusplus hopsweep_warnings)
