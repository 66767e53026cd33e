#pragma once

#include <string>

#include "core/model/user_error.h"
#include "core/store/results_store.h"

// `hopsweep export ID --format netcdf --out FILE`: a sweep's grid as a NetCDF-4 file following
// the CF conventions, for xarray and every other array tool. One dimension per swept axis
// (grid_layout.h), every output of model::SampleFields() a double variable over all of them
// with its units and NaN as the fill value of missing points, the status a flagged byte
// variable, the spec and provenance as global attributes. Written one theta0 line at a time in
// grid order (each line one chunk), so memory stays bounded by one line whatever the sweep's
// size; the file appears complete or not at all (written beside it, then renamed).

namespace hopsweep::netcdf {

// A file NetCDF could not write: one "hopsweep: error:" line naming the file.
class NetcdfError : public UserError {
 public:
  using UserError::UserError;
};

struct ExportSummary {
  std::uint64_t points = 0;   // grid points in the file
  std::uint64_t stored = 0;   // of which stored (the others are fill values)
};

// Throws NetcdfError naming the file for a NetCDF failure, model::ValidationError for a sweep
// that has no grid (an adaptive one).
ExportSummary ExportNetcdf(store::ResultsStore& store, const store::SweepRow& sweep, const std::string& path);

}  // namespace hopsweep::netcdf
