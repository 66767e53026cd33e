# hopsweep_output: how results are printed, by every layer above: rows as a table, CSV or JSON
# (result_printer), numbers as text (number_text.h), a sample's report, the progress line, HTML
# escaping, the HTML templates and the one table renderer of the report and the dashboard.
# Nothing here reads a database or parses flags.

# hopsweep_embed_files(OUT HEADER NAMESPACE FILES...): OUT, a C++ file generated at build time
# that defines NAMESPACE::kEmbeddedFiles (declared in HEADER) from FILES (embed_files.cmake).
# client/serve embeds its JS the same way.
function(hopsweep_embed_files out header namespace)
  set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_files.cmake)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} "-DINPUTS=${ARGN}" -DOUT=${out} -DHEADER=${header} -DNAMESPACE=${namespace}
            -P ${script}
    DEPENDS ${ARGN} ${script}
    COMMENT "Embedding ${ARGN}"
    VERBATIM)
endfunction()

# The templates (Mustache, Debian libkainjow-mustache-dev, header-only) and the one stylesheet
# of the report and the dashboard.
set(HOPSWEEP_OUTPUT_ASSETS hopsweep.css table.mustache note.mustache figure.mustache report_page.mustache
  dashboard_page.mustache sweeps_page.mustache sweep_page.mustache query_page.mustache unknown_sweep.mustache
  design_page.mustache unknown_design.mustache
  view_table.mustache plots.mustache fits.mustache heading.mustache pre.mustache)
list(TRANSFORM HOPSWEEP_OUTPUT_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/assets/)
hopsweep_embed_files(${CMAKE_CURRENT_BINARY_DIR}/output_assets.cc client/output/embedded_files.h hopsweep::client
  ${HOPSWEEP_OUTPUT_ASSETS})

add_library(hopsweep_output
  embedded_files.cc
  html_escape.cc
  html_table.cc
  html_template.cc
  progress_bar.cc
  report.cc
  result_printer.cc
  sample_report.cc
  ${CMAKE_CURRENT_BINARY_DIR}/output_assets.cc
)
find_path(HOPSWEEP_MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)
target_include_directories(hopsweep_output PUBLIC ${PROJECT_SOURCE_DIR} ${HOPSWEEP_MUSTACHE_INCLUDE_DIR})
target_link_libraries(hopsweep_output PUBLIC hopsweep_model nlohmann_json::nlohmann_json PRIVATE hopsweep_warnings)
