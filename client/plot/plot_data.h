#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

// Data preparation for the figures, as pure functions: scattered cells to a grid, cell edges
// of a heatmap, infeasible runs of a theta0 line, and where a sampled curve crosses a level.

namespace hopsweep::plot {

// A field on a rectangular grid: z(i, j) at (x[i], y[j]), NaN where there is no value.
struct Grid {
  std::vector<double> x;  // ascending, distinct
  std::vector<double> y;  // ascending, distinct
  std::vector<double> z;  // x.size() * y.size(), z[i * y.size() + j]
  double at(std::size_t i, std::size_t j) const { return z[i * y.size() + j]; }
};

struct GridPoint {
  double x, y, z;
};

// The distinct x and y of the points (compared exactly: cell values come from one grid spec)
// and z at each; NaN where no point lies. Throws PlotError when two points share (x, y).
Grid AssembleGrid(std::span<const GridPoint> points);

// Edges of heatmap cells centred on ascending nodes: midpoints between neighbours, the ends half
// a spacing beyond the first and last node; one node gets +-10 % of |x| (or +-0.5 when x = 0).
std::vector<double> CellEdges(std::span<const double> nodes);

// Smallest and largest finite z; nullopt when there is none.
std::optional<std::pair<double, double>> FiniteRange(std::span<const double> z);

struct Interval {
  double from, to;
};

// x ascending, feasible[i] for x[i]: each maximal run of infeasible points as an interval from
// halfway to the feasible point before it (or the run's first point, at the start) to halfway
// to the feasible point after it (or the run's last point, at the end).
std::vector<Interval> InfeasibleIntervals(std::span<const double> x, const std::vector<bool>& feasible);

// The first x at which y, sampled at ascending x, rises through `level`, by linear interpolation
// between the last sample below and the first at or above it; nullopt if it never does.
std::optional<double> UpwardCrossing(std::span<const double> x, std::span<const double> y, double level);

}  // namespace hopsweep::plot
