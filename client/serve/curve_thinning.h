#pragma once

#include <cstddef>
#include <span>
#include <vector>

// Fewer points for a curve the browser draws: at 10^6 stored points a page cannot take every
// one and stay interactive, but a thinned curve must keep what a reader looks for: its ends,
// its minimum (the optimum) and its extremes. Pure: values in, kept indices out.

namespace hopsweep::serve {

// Indices (ascending) of at most max_points of the n = y.size() samples of a curve in x order:
// all of them when n <= max_points; else the first and the last, and of each of
// (max_points - 2) / 2 runs of consecutive samples between them, the smallest and the largest y
// (min-max decimation: no peak or trough of the curve is lost, the global minimum is always
// kept). max_points below 4 is taken as 4.
std::vector<std::size_t> ThinCurve(std::span<const double> y, std::size_t max_points);

}  // namespace hopsweep::serve
