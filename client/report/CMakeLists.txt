# hopsweep_report: the HTML report's sections and tables (`hopsweep report`), from analysis
# results and figures.
add_library(hopsweep_report
  design_section.cc
  figures.cc
  html.cc
  report_data.cc
  tables.cc
)
target_include_directories(hopsweep_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_report
  PUBLIC hopsweep_plot hopsweep_analysis hopsweep_output hopsweep_store PRIVATE hopsweep_warnings)
