# hopsweep_analysis: what the researcher runs sweeps for: per-cell optima of stored sweeps and
# correction-factor fits, solved with SuiteSparseQR (a dense Eigen QR is the test reference).
add_library(hopsweep_analysis
  cell_columns.cc
  cell_optima.cc
  error_rows.cc
  error_table.cc
  fit_file.cc
  fit_run.cc
  fits.cc
  least_squares.cc
  surface_fit.cc
)
target_include_directories(hopsweep_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopsweep_analysis
  PUBLIC hopsweep_store hopsweep_output Eigen3::Eigen SuiteSparse::SPQR PRIVATE hopsweep_warnings)
