#include "client/plot/cell_heatmaps.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "client/plot/plot_data.h"
#include "client/plot/heatmap_axes.h"
#include "client/plot/labels.h"
#include "core/model/analytic.h"
#include "core/model/units.h"

namespace hopsweep::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Contours of the analytic formula are evaluated on this many nodes per axis.
constexpr int kContourNodes = 41;

// A heatmap of one value per selected cell over two cell axes; every other cell column must
// take one value.
plot::Grid CellGrid(const FigureRequest& c, const SweepData& data, const std::string& x, const std::string& y,
                    const std::function<double(const analysis::CellOptimum&)>& value) {
  for (const std::string& col : VaryingColumns(data.optima)) {
    if (col == x || col == y) continue;
    std::set<std::string> values;
    for (const auto& o : data.optima) {
      const std::string text = analysis::CellText(o, col);
      values.insert(text.empty() ? "none" : text);
    }
    std::string list;
    for (const std::string& v : values) list += (list.empty() ? "" : ", ") + v;
    throw PlotError(PlotPrefix(c) + " over " + x + " and " + y + ": column " + col + " takes " +
                       std::to_string(values.size()) + " values (" + list + "); fix it with --where, e.g. --where \"" +
                       col + " = " + (IsTextColumn(col) ? "'" + *values.begin() + "'" : *values.begin()) + "\"");
  }
  std::vector<plot::GridPoint> points;
  for (const auto& o : data.optima) {
    const double vx = AxisValue(o, x), vy = AxisValue(o, y);
    if (!std::isfinite(vx) || !std::isfinite(vy)) {
      throw PlotError(PlotPrefix(c) + ": axis " + (std::isfinite(vx) ? y : x) + " has no value in some cells");
    }
    points.push_back({vx, vy, value(o)});
  }
  return HeatmapGrid(c, points);
}

// Eq. (41) in degrees for every cell, also where the motor holds the optimum at theta0,crit
// (analysis::PrefactorFree leaves those out); NaN for h <= L.
double Eq41Deg(const analysis::CellOptimum& o) {
  const auto an = model::PrefactorFreeOptimum(o.params.robot, o.apex_height_m);
  return an ? model::kPrefactorEq41 * *an / model::kDegToRad : kNaN;
}

// Eq. (41) over the heatmap's range, the other parameters those of the (single-valued) cells.
std::optional<plot::ContourSet> Eq41Contours(const analysis::CellOptimum& base, const plot::Grid& grid,
                                             const std::string& x, const std::string& y) {
  auto nodes = [](const std::vector<double>& v) {
    const std::vector<double> edges = plot::CellEdges(v);
    const double lo = edges.front() > 0 ? edges.front() : v.front() / 2, hi = edges.back();
    std::vector<double> out;
    for (int i = 0; i < kContourNodes; ++i) out.push_back(lo + (hi - lo) * i / (kContourNodes - 1));
    return out;
  };
  plot::ContourSet set;
  set.field.x = nodes(grid.x);
  set.field.y = nodes(grid.y);
  // The two axes set through the parameter table on the (single-valued) cells' parameters.
  const model::ParamField& fx = *analysis::FindCellField(x);
  const model::ParamField& fy = *analysis::FindCellField(y);
  for (double vx : set.field.x) {
    for (double vy : set.field.y) {
      model::HopperParams params = base.params;
      model::GaitParams gait{base.apex_height_m, 0.0};
      fx.set(vx, params, gait);
      fy.set(vy, params, gait);
      const auto an = model::PrefactorFreeOptimum(params.robot, gait.apex_height_m);
      if (!an) return std::nullopt;  // h <= L somewhere: the formula does not apply
      set.field.z.push_back(model::kPrefactorEq41 * *an / model::kDegToRad);
    }
  }
  set.label = "Eq. (41)";
  return set;
}

// The subtitle's fixed parameters: the robot's not on an axis (SharedParams), then those the
// request's panel holds fixed that SharedParams does not name.
std::string FixedParams(const FigureRequest& c, const analysis::CellOptimum& o, const std::string& x, const std::string& y) {
  const std::string fixed = SharedParams(o, {x, y});
  const std::string panel = PanelParams(o, c.panel_columns, {x, y});
  return fixed + (fixed.empty() || panel.empty() ? "" : ", ") + panel;
}

// "sweep ID: FIXED". A panel's subtitle also names the values its panel fixes, so it leaves out
// the sweep (its page names it) and the formula (the title's Eq. (41)) to still fit the page.
std::string Subtitle(const FigureRequest& c, const std::string& fixed) {
  if (!c.panel_columns.empty()) return fixed;
  return "sweep " + c.sweep_id + (fixed.empty() ? "" : ": " + fixed);
}

// Contour levels at a round step (1, 2 or 5 x 10^n), about six over [lo, hi].
std::vector<double> RoundLevels(double lo, double hi) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / 6, decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / decade < 1.5 ? decade : raw / decade < 3.5 ? 2 * decade : raw / decade < 7.5 ? 5 * decade : 10 * decade;
  std::vector<double> levels;
  for (double v = std::ceil(lo / step) * step; v <= hi; v += step) levels.push_back(v);
  return levels;
}

}  // namespace

std::pair<std::string, std::string> CellHeatmapAxes(const FigureRequest& c, const SweepData& data) {
  std::vector<std::string> allowed;
  for (const auto& [name, label] : NumericAxes()) allowed.push_back(name);
  return ChooseHeatmapAxes(c, VaryingColumns(data.optima), allowed);
}

double CellHeatmapValue(FigureKind kind, const analysis::CellOptimum& o) {
  if (kind == FigureKind::kOptimum) return o.theta0_opt_deg;
  if (kind == FigureKind::kPremium) return o.stable_premium_pct.value_or(kNaN);
  const double an = Eq41Deg(o);
  return std::isfinite(an) ? 100.0 * (o.theta0_opt_deg - an) / o.theta0_opt_deg : kNaN;
}

Heatmap CellHeatmap(const FigureRequest& c, const SweepData& data) {
  const auto [x, y] = CellHeatmapAxes(c, data);
  const auto value = [&c](const analysis::CellOptimum& o) { return CellHeatmapValue(c.kind, o); };
  plot::Heatmap map;
  const std::string fixed = FixedParams(c, data.optima[0], x, y);
  if (c.kind == FigureKind::kOptimum) {
    map.field = CellGrid(c, data, x, y, value);
    map.title = "Energy-optimal touchdown angle #gh#d0,opt#u";
    map.z_label = "#gh#d0,opt#u (deg)";
    map.value_format = "%.2f°";
    map.contours = Eq41Contours(data.optima[0], map.field, x, y);
    if (map.contours) {
      const auto range = plot::FiniteRange(map.field.z);
      map.contours->levels = RoundLevels(range->first - 2, range->second + 2);
    }
    const std::string formula = c.panel_columns.empty() ? " 1.2 (m g h#dd#u/(k L²))#u1/4#d" : "";
    map.subtitle = Subtitle(c, fixed) +
                   (map.contours ? " · red: Eq. (41)" + formula : " · no Eq. (41): h <= L in part of the range");
  } else if (c.kind == FigureKind::kPremium) {
    const bool any = std::any_of(data.optima.begin(), data.optima.end(),
                                 [](const analysis::CellOptimum& o) { return o.stable_premium_pct.has_value(); });
    if (!any) {
      throw PlotError(PlotPrefix(c) + ": no selected cell has a self-stable gait in its grid (the sweep's [solver] "
                      "stability is off, or |lambda| >= 1 at every feasible angle)");
    }
    map.field = CellGrid(c, data, x, y, value);
    map.title = "What self-stability costs: ê premium over ê#dmin#u";
    map.z_label = "premium (%)";
    map.value_format = "%.2f %%";
    map.subtitle = Subtitle(c, fixed) + " · grey: no cell, or no self-stable gait";
  } else {
    map.field = CellGrid(c, data, x, y, value);
    map.title = "Relative error of Eq. (41): s = (#gh#dnum#u - #gh#d41#u)/#gh#dnum#u";
    map.z_label = "s (%)";
    map.value_format = "%.2f %%";
    map.subtitle = Subtitle(c, fixed) + " · grey: no cell (or h <= L)";
  }
  DisplayAxes(map, x, y);
  return map;
}

}  // namespace hopsweep::plot
