#include "client/plot/heatmap_axes.h"

#include <algorithm>

#include "client/plot/labels.h"
#include "client/plot/plot_data.h"
#include "core/model/validation_error.h"

namespace hopsweep::plot {
namespace {

std::string AllowedAxes(const std::vector<std::string>& names) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "|" : "") + names[i];
  return s;
}

}  // namespace

std::pair<std::string, std::string> ChooseHeatmapAxes(const FigureRequest& c, const std::vector<std::string>& varying,
                                                      const std::vector<std::string>& allowed) {
  for (const auto& [flag, value] : {std::pair{"--x", c.x_axis}, std::pair{"--y", c.y_axis}}) {
    if (!value.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      throw model::ValidationError(flag, value, AllowedAxes(allowed));
    }
  }
  std::vector<std::string> candidates;
  for (const std::string& v : varying) {
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end() && v != c.x_axis && v != c.y_axis) candidates.push_back(v);
  }
  std::string x = c.x_axis, y = c.y_axis;
  if (x.empty() && !candidates.empty()) { x = candidates.front(); candidates.erase(candidates.begin()); }
  if (y.empty() && !candidates.empty()) y = candidates.front();
  if (x.empty() || y.empty()) {
    throw PlotError(PlotPrefix(c) + " needs two axes, but " +
                       (varying.empty() ? std::string("no axis varies") : "only " + AllowedAxes(varying).substr(7) + " varies") +
                       (allowed.empty() ? std::string() : ": give --x and --y (" + AllowedAxes(allowed) + ")"));
  }
  if (x == y) throw model::ValidationError("--y", y, "an axis other than --x " + x);
  return {x, y};
}

Grid HeatmapGrid(const FigureRequest& request, std::span<const GridPoint> points) {
  try {
    return AssembleGrid(points);
  } catch (const PlotError& e) {
    throw PlotError(PlotPrefix(request) + ": " + e.what());
  }
}

void DisplayAxes(Heatmap& map, const std::string& x, const std::string& y) {
  auto scale = [](std::vector<double>& v, double f) { for (double& e : v) e *= f; };
  const double fx = x == "k" ? 1e-3 : 1.0, fy = y == "k" ? 1e-3 : 1.0;
  scale(map.field.x, fx);
  scale(map.field.y, fy);
  if (map.contours) {
    scale(map.contours->field.x, fx);
    scale(map.contours->field.y, fy);
  }
  map.x_label = x == "k" ? "k (kN/m)" : AxisLabel(x);
  map.y_label = y == "k" ? "k (kN/m)" : AxisLabel(y);
}

}  // namespace hopsweep::plot
