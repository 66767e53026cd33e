#include "client/plot/plot_data.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "client/plot/plot_stream.h"

namespace hopsweep::plot {
namespace {

std::vector<double> Distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t IndexOf(const std::vector<double>& sorted, double value) {
  return static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), value) - sorted.begin());
}

}  // namespace

Grid AssembleGrid(std::span<const GridPoint> points) {
  Grid grid;
  std::vector<double> xs, ys;
  for (const GridPoint& p : points) {
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  grid.x = Distinct(std::move(xs));
  grid.y = Distinct(std::move(ys));
  grid.z.assign(grid.x.size() * grid.y.size(), std::numeric_limits<double>::quiet_NaN());
  for (const GridPoint& p : points) {
    double& z = grid.z[IndexOf(grid.x, p.x) * grid.y.size() + IndexOf(grid.y, p.y)];
    if (!std::isnan(z)) {
      throw PlotError("two values at the same grid point (" + std::to_string(p.x) + ", " +
                      std::to_string(p.y) + ")");
    }
    z = p.z;
  }
  return grid;
}

std::vector<double> CellEdges(std::span<const double> nodes) {
  if (nodes.empty()) return {};
  if (nodes.size() == 1) {
    const double half = nodes[0] == 0.0 ? 0.5 : 0.1 * std::abs(nodes[0]);
    return {nodes[0] - half, nodes[0] + half};
  }
  std::vector<double> edges = {nodes[0] - (nodes[1] - nodes[0]) / 2};
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) edges.push_back((nodes[i] + nodes[i + 1]) / 2);
  edges.push_back(nodes.back() + (nodes.back() - nodes[nodes.size() - 2]) / 2);
  return edges;
}

std::optional<std::pair<double, double>> FiniteRange(std::span<const double> z) {
  std::optional<std::pair<double, double>> range;
  for (double v : z) {
    if (!std::isfinite(v)) continue;
    if (!range) range = {v, v};
    range->first = std::min(range->first, v);
    range->second = std::max(range->second, v);
  }
  return range;
}

std::vector<Interval> InfeasibleIntervals(std::span<const double> x, const std::vector<bool>& feasible) {
  if (x.size() != feasible.size()) throw PlotError("InfeasibleIntervals: x and feasible differ in length");
  std::vector<Interval> out;
  std::size_t i = 0;
  while (i < x.size()) {
    if (feasible[i]) { ++i; continue; }
    std::size_t last = i;
    while (last + 1 < x.size() && !feasible[last + 1]) ++last;
    const double from = i == 0 ? x[i] : (x[i - 1] + x[i]) / 2;
    const double to = last + 1 == x.size() ? x[last] : (x[last] + x[last + 1]) / 2;
    out.push_back({from, to});
    i = last + 1;
  }
  return out;
}

std::optional<double> UpwardCrossing(std::span<const double> x, std::span<const double> y, double level) {
  for (std::size_t i = 0; i + 1 < x.size() && i + 1 < y.size(); ++i) {
    if (y[i] < level && y[i + 1] >= level) {
      return x[i] + (level - y[i]) * (x[i + 1] - x[i]) / (y[i + 1] - y[i]);
    }
  }
  return std::nullopt;
}

}  // namespace hopsweep::plot
