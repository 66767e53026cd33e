#include "client/plot/fit_heatmaps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "client/plot/plot_data.h"
#include "client/plot/heatmap_axes.h"
#include "client/plot/labels.h"

namespace hopsweep::plot {
namespace {

// The coordinates a fit file gives each residual, in the order NumericAxes() puts cell columns.
const std::vector<std::string>& ResidualAxes() {
  static const std::vector<std::string> axes = {"m", "k", "L", "h"};
  return axes;
}

double Coordinate(const analysis::FitResidual& r, const std::string& axis) {
  if (axis == "m") return r.m;
  if (axis == "k") return r.k;
  if (axis == "L") return r.L;
  return r.h;
}

}  // namespace

analysis::FitFile ReadPlotFit(const FigureRequest& c) {
  if (c.fit_path.empty()) throw PlotError(PlotPrefix(c) + " draws a fit: give --fit FILE (from hopsweep fit --out)");
  const analysis::FitFile fit = analysis::ReadFitFile(c.fit_path);
  CheckFitOfSweep(c, fit);
  return fit;
}

void CheckFitOfSweep(const FigureRequest& c, const analysis::FitFile& fit) {
  if (fit.sweep_id != c.sweep_id) {
    throw PlotError("fit file " + c.fit_path + " is for sweep " + fit.sweep_id + ", not " + c.sweep_id);
  }
}

Heatmap SurfaceHeatmap(const FigureRequest& c, const analysis::FitFile& fit) {
  if (!fit.surface) {
    throw PlotError("fit file " + c.fit_path + " holds a '" + std::string(analysis::Name(fit.fit)) +
                       "' fit; the surface plot needs one from hopsweep fit --model surface");
  }
  // ReadFitFile has checked one correction factor per node and at least two nodes per axis, so
  // every axis varies.
  const std::vector<analysis::SurfaceAxis>& axes = fit.surface->surface.axes;
  const std::vector<double>& correction = fit.surface->surface.correction;
  std::vector<std::string> names;
  for (const analysis::SurfaceAxis& axis : axes) names.push_back(axis.name);
  const auto [x, y] = ChooseHeatmapAxes(c, names, names);
  const std::size_t ix = static_cast<std::size_t>(std::find(names.begin(), names.end(), x) - names.begin());
  const std::size_t iy = static_cast<std::size_t>(std::find(names.begin(), names.end(), y) - names.begin());
  std::vector<std::size_t> index(axes.size());  // other axes at their middle node
  std::string at;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    index[a] = axes[a].nodes.size() / 2;
    if (a != ix && a != iy) at += ", " + names[a] + " = " + FormatNumber("%g", axes[a].nodes[index[a]]) + " (middle node)";
  }
  std::vector<plot::GridPoint> points;
  for (std::size_t i = 0; i < axes[ix].nodes.size(); ++i) {
    for (std::size_t j = 0; j < axes[iy].nodes.size(); ++j) {
      index[ix] = i;
      index[iy] = j;
      std::size_t flat = 0;  // row-major, last axis fastest
      for (std::size_t a = 0; a < axes.size(); ++a) flat = flat * axes[a].nodes.size() + index[a];
      points.push_back({axes[ix].nodes[i], axes[iy].nodes[j], correction[flat]});
    }
  }
  plot::Heatmap map;
  map.field = HeatmapGrid(c, points);
  map.title = "Fitted correction factor c (#gh#d0,opt#u = c (m g h#dd#u/(k L²))#u1/4#d)";
  map.subtitle = "sweep " + c.sweep_id + ", model " + fit.surface->physics_model + at +
                 FormatNumber(", #gl = %.3g", fit.surface->lambda) +
                 FormatNumber(", leave-one-out rms %.3g %%", 100 * fit.surface->loo_rms_relative);
  DisplayAxes(map, x, y);
  map.z_label = "correction factor c";
  map.value_format = "%.3f";
  return map;
}

Heatmap ResidualHeatmap(const FigureRequest& c, const analysis::FitFile& fit) {
  if (fit.residuals.empty()) throw PlotError("fit file " + c.fit_path + " has no residuals");
  const std::string physics = fit.surface ? fit.surface->physics_model : "";
  std::vector<std::string> varying;
  for (const std::string& a : ResidualAxes()) {
    std::set<double> values;
    for (const analysis::FitResidual& r : fit.residuals) values.insert(Coordinate(r, a));
    if (values.size() > 1) varying.push_back(a);
  }
  const auto [x, y] = ChooseHeatmapAxes(c, varying, ResidualAxes());
  std::map<std::pair<double, double>, double> worst;  // max |relative| per (x, y)
  bool collapsed = false;
  for (const analysis::FitResidual& r : fit.residuals) {
    if (!physics.empty() && model::Name(r.model) != physics) continue;
    const double s = 100.0 * r.relative;
    const auto key = std::pair{Coordinate(r, x), Coordinate(r, y)};
    auto it = worst.find(key);
    if (it == worst.end()) worst[key] = s;
    else { collapsed = true; if (std::abs(s) > std::abs(it->second)) it->second = s; }
  }
  std::vector<plot::GridPoint> points;
  for (const auto& [key, s] : worst) points.push_back({key.first, key.second, s});
  plot::Heatmap map;
  map.field = HeatmapGrid(c, points);
  map.title = "Residuals of the " + std::string(analysis::Name(fit.fit)) + " fit: (#gh#dnum#u - #gh#dfit#u)/#gh#dnum#u";
  map.subtitle = "sweep " + c.sweep_id + (physics.empty() ? "" : ", model " + physics) +
                 FormatNumber(", rms %.3g %%", 100 * fit.rms_relative_residual) +
                 (collapsed ? " · cells differing in other axes: largest |residual| shown" : "");
  DisplayAxes(map, x, y);
  map.z_label = "relative residual (%)";
  map.value_format = "%.3f %%";
  return map;
}

}  // namespace hopsweep::plot
