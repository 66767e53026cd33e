#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/spec/sweep_spec.h"

// How a sweep's grid becomes arrays: one dimension per swept spec axis (more than one value), in
// the spec's decoding order (slowest first, theta0 last), so a point's index is its linear index
// in C order and a theta0 line is one contiguous run; a parameter with one value throughout is a
// scalar coordinate instead (so `ehat.sel(model="full", h=0.57)` leaves only what was swept). Each dimension carries the parameters that vary along it as
// coordinates: its own parameter for a numeric axis (a dimension coordinate: h, m, theta0_deg),
// the model or touchdown names for those axes, and every parameter a [[rows]] or motor set
// changes, as auxiliary coordinates of a `cell` or `motor` dimension. Pure: no file is touched.

namespace hopsweep::netcdf {

struct Coordinate {
  std::string name;                  // a parameter's column name (model::ParamFields)
  std::string unit;                  // UDUNITS spelling ("kg m2", "degree"); empty: none
  std::vector<double> numbers;       // one per index of the dimension (NaN: none, e.g. no V_max)
  std::vector<std::string> labels;   // for a text parameter instead of numbers
};

struct Dimension {
  std::string name;   // "model", "h", "theta0_deg", "cell" (a [[rows]] axis), "motor"
  std::size_t size = 0;
  std::vector<Coordinate> coordinates;  // the first is the dimension coordinate when it has the dimension's name
};

struct GridLayout {
  std::vector<Dimension> dimensions;  // the swept axes, decoding order (theta0 last when swept)
  std::vector<Coordinate> scalars;    // parameters with one value at every point
  std::uint64_t points = 0;
  std::size_t line = 1;               // points per theta0 line: the last dimension's size when it is theta0
};

// Throws model::ValidationError for an adaptive sweep (theta0 = "optimize"): its samples form
// no theta0 grid.
GridLayout LayoutOf(const spec::SweepSpec& spec);

// The UDUNITS spelling of a unit as hopsweep writes it ("kg m²" -> "kg m2", "deg" -> "degree").
std::string UdunitsOf(std::string_view unit);

}  // namespace hopsweep::netcdf
