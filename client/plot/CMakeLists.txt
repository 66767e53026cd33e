# hopsweep_plot: the figures of stored sweeps and fits. figures.cc renders plain figure structs
# in-process with PLplot (Debian libplplot-dev, cairo driver) to PNG or SVG files; the builders
# (curves, cell_heatmaps, fit_heatmaps) make those structs from cell optima, samples and fit
# files. Nothing here parses flags; sweep_data.cc is the one reader of a database.
add_library(hopsweep_plot
  cell_heatmaps.cc
  curves.cc
  design_figures.cc
  figure_csv.cc
  figure_request.cc
  heatmap.cc
  legend_place.cc
  line_plot.cc
  page.cc
  fit_heatmaps.cc
  heatmap_axes.cc
  labels.cc
  plot_data.cc
  plot_stream.cc
  render.cc
  sweep_data.cc
  text_fit.cc
)
target_include_directories(hopsweep_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_plot
  PUBLIC hopsweep_analysis hopsweep_output hopsweep_store hopsweep_model PkgConfig::PLPLOT PRIVATE hopsweep_warnings)
