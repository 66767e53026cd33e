# hopsweep_store: the SQLite results database (sweeps, samples, exactly-once links, filters).
find_package(SQLite3 REQUIRED)
add_library(hopsweep_store
  db_files.cc
  point_reader.cc
  results_queries.cc
  design_rows.cc
  results_store.cc
  sample_rows_table.cc
  schema.cc
  sqlite.cc
  sweep_json.cc
  verification.cc
  where_filter.cc
)
target_include_directories(hopsweep_store PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_store PUBLIC hopsweep_model hopsweep_spec hopsweep_protocol SQLite::SQLite3 nlohmann_json::nlohmann_json PRIVATE hopsweep_warnings)

# The sample_rows table as a loadable SQLite extension for sqlite3 and Python (docs/results.md).
add_library(hopsweep_sqlite MODULE extension.cc)
target_link_libraries(hopsweep_sqlite PRIVATE hopsweep_store hopsweep_warnings)
