# hopsweep_output: how results are printed, by every layer above: rows as a table, CSV or JSON
# (result_printer), numbers as text (number_text.h), a sample's report, the progress line, HTML
# escaping. Nothing here reads a database or parses flags.
add_library(hopsweep_output
  html_escape.cc
  progress_bar.cc
  report.cc
  result_printer.cc
  sample_report.cc
)
target_include_directories(hopsweep_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_output PUBLIC hopsweep_model nlohmann_json::nlohmann_json PRIVATE hopsweep_enum_names hopsweep_warnings)
