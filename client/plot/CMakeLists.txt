# hopsweep_plot: figures rendered in-process by PLplot (Debian libplplot-dev, cairo driver) to PNG
# or SVG files. Plot functions take plain data structs; nothing here reads a database.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(hopsweep_plot
  figures.cc
  plot_data.cc
  plot_stream.cc
)
target_include_directories(hopsweep_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_plot PUBLIC PkgConfig::PLPLOT PRIVATE hopsweep_warnings)
