#include "client/plot/curves.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "client/plot/plot_data.h"
#include "client/plot/labels.h"
#include "core/model/analytic.h"
#include "core/model/units.h"

namespace hopsweep::plot {
namespace {


bool Stable(double eigenvalue) { return std::abs(eigenvalue) < 1.0; }

// A cell's e_hat curve. Where the samples carry lambda, each segment is dashed unless both
// its ends are self-stable, and a segment whose ends differ is split where |lambda| = 1 by
// linear interpolation between the two grid points (grid resolution; so is the mark there).
// A point without lambda among points with it (no gait) is not drawn, like any such point.
plot::Series Curve(const std::vector<SamplePoint>& points, std::string label, std::vector<std::pair<double, double>>& boundaries) {
  plot::Series s;
  s.label = std::move(label);
  std::vector<const SamplePoint*> drawn;
  for (const SamplePoint& p : points) {
    if (p.gait && std::isfinite(p.ehat)) drawn.push_back(&p);
  }
  const bool stability = std::any_of(drawn.begin(), drawn.end(), [](const SamplePoint* p) { return std::isfinite(p->eigenvalue); });
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const SamplePoint& b = *drawn[i];
    if (stability && i > 0) {
      const SamplePoint& a = *drawn[i - 1];
      const bool sa = Stable(a.eigenvalue), sb = Stable(b.eigenvalue);
      if (sa != sb && std::isfinite(a.eigenvalue) && std::isfinite(b.eigenvalue)) {
        const double ga = std::abs(a.eigenvalue) - 1, gb = std::abs(b.eigenvalue) - 1;
        const double f = ga / (ga - gb);  // in [0, 1]: ga and gb differ in sign (or one is 0)
        const double x = a.theta_deg + f * (b.theta_deg - a.theta_deg), y = a.ehat + f * (b.ehat - a.ehat);
        s.x.push_back(x);
        s.y.push_back(y);
        s.segment_dashed.push_back(!sa);
        boundaries.emplace_back(x, y);
        s.segment_dashed.push_back(!sb);
      } else {
        s.segment_dashed.push_back(!(sa && sb));
      }
    }
    s.x.push_back(b.theta_deg);
    s.y.push_back(b.ehat);
  }
  return s;
}

// For the motor plot: the voltage-limited cells and the cells of the same robot with another
// motor (Fig. 6 sets the limited optimum beside the unlimited one); other robots would only
// crowd the plot and sit under a shading that is not theirs.
std::vector<analysis::CellOptimum> MotorCells(const std::vector<analysis::CellOptimum>& optima) {
  // A robot: a cell's values in every robot column but the motor's.
  auto robot = [](const analysis::CellOptimum& o) {
    std::vector<model::ParamValue> values;
    for (const std::string& column : analysis::RobotColumns()) {
      if (!analysis::IsMotorColumn(column)) values.push_back(analysis::CellValue(o, *analysis::FindCellField(column)));
    }
    return values;
  };
  std::set<std::vector<model::ParamValue>> limited;
  for (const auto& o : optima) {
    if (o.params.motor.max_voltage_V) limited.insert(robot(o));
  }
  std::vector<analysis::CellOptimum> out;
  for (const auto& o : optima) {
    if (limited.count(robot(o))) out.push_back(o);
  }
  return out.empty() ? optima : out;
}

// The plot's titles and legend labels; the fixed parameters in its subtitle.
LinePlot CurveFrame(const FigureRequest& c, const std::vector<analysis::CellOptimum>& cells,
                    const std::vector<std::string>& varying, bool motor) {
  plot::LinePlot plot;
  plot.title = motor ? "Motor-limited optimum (cf. paper Fig. 6)" : "Energy per metre along #gh#d0#u (cf. paper Fig. 3)";
  const std::string shared = SharedParams(cells[0], varying, motor);
  const std::string panel = PanelParams(cells[0], c.panel_columns, varying, motor);
  const std::string fixed = shared + (shared.empty() || panel.empty() ? "" : ", ") + panel;
  plot.subtitle = "sweep " + c.sweep_id + (fixed.empty() ? "" : ": " + fixed);
  plot.x_label = "touchdown angle #gh#d0#u (deg)";
  plot.y_label = "energy per metre ê (J/m)";
  plot.points_label = motor ? "optimum (motor-feasible)" : "optimum (refined)";
  plot.shaded_label = "motor saturates (V > V#dmax#u)";
  plot.boundaries_label = "self-stability boundary |λ| = 1";
  return plot;
}

// One voltage-limited cell's limits on the motor plot: where its motor saturates (shaded) and
// its critical angle, simulated and by Eqs. (36)+(48) (markers; `tag` names the curve).
void AddMotorLimits(LinePlot& plot, const analysis::CellOptimum& o, const std::vector<SamplePoint>& points,
                    double vmax, const std::string& tag) {
  std::vector<double> theta, v;
  std::vector<bool> feasible;
  for (const SamplePoint& p : points) {
    if (!p.gait) continue;
    theta.push_back(p.theta_deg);
    v.push_back(p.v_peak);
    feasible.push_back(p.motor_feasible);
  }
  std::vector<plot::Interval> intervals = plot::InfeasibleIntervals(theta, feasible);
  const std::optional<double> crit = plot::UpwardCrossing(theta, v, vmax);
  const double step = theta.size() > 1 ? theta[1] - theta[0] : 0.0;
  for (plot::Interval& i : intervals) {
    // A run starts halfway into the grid gap; the simulated critical angle, within that
    // gap, is the better boundary.
    if (crit && std::abs(*crit - i.from) <= step / 2) i.from = *crit;
    plot.shaded.push_back(i);
  }
  if (crit) plot.markers.push_back({*crit, "#gh#d0,crit#u simulated = " + FormatNumber("%.2f°", *crit) + tag});
  if (const auto eq36 = model::CriticalAngleEq36(o.params.robot, o.params.motor, o.apex_height_m)) {
    plot.markers.push_back({*eq36 / model::kDegToRad,
                            "#gh#d0,crit#u Eq. (36)+(48) = " + FormatNumber("%.2f°", *eq36 / model::kDegToRad) + tag});
  }
}

// A motor plot with nothing to show is refused when no cell has a voltage limit at all.
void CheckMotorPlotHasLimits(const LinePlot& plot, const std::vector<analysis::CellOptimum>& cells) {
  if (!plot.shaded.empty() || !plot.markers.empty()) return;
  bool limited = false;
  for (const auto& o : cells) limited = limited || std::isfinite(AxisValue(o, "vmax"));
  if (!limited) {
    throw PlotError("plot motor: no selected cell has a voltage limit (column vmax is empty); "
                    "the motor plot needs a sweep with V_max");
  }
}

}  // namespace

LinePlot CurvePlot(const FigureRequest& c, const SweepData& data) {
  const bool motor = c.kind == FigureKind::kMotor;
  const std::vector<analysis::CellOptimum> cells = motor ? MotorCells(data.optima) : data.optima;
  if (cells.size() > kMaxCurves) {
    throw PlotError(PlotPrefix(c) + ": " + std::to_string(cells.size()) +
                       " cells selected, at most " + std::to_string(kMaxCurves) +
                       " curves fit one plot; narrow them with --where");
  }
  const std::vector<std::string> varying = VaryingColumns(cells);
  plot::LinePlot plot = CurveFrame(c, cells, varying, motor);
  for (const auto& o : cells) {
    const std::vector<SamplePoint>& points = SamplesOf(data, o);
    std::vector<std::pair<double, double>> boundaries;
    plot::Series s = Curve(points, CellLabel(o, varying), boundaries);
    if (s.x.empty()) continue;
    // SLIP and full model often coincide: the full model is dashed so both stay visible (where
    // dashes say instead that a gait is not self-stable, the legend's labels tell them apart).
    s.dashed = o.params.model.kind == model::ModelKind::kFull && std::find(varying.begin(), varying.end(), "model") != varying.end();
    plot.series.push_back(s);
    for (const auto& [x, y] : boundaries) plot.boundaries.push_back({plot.series.size() - 1, x, y});
    if (!s.segment_dashed.empty()) plot.dashed_label = "dashed: not self-stable (|λ| ≥ 1)";
    plot.points.push_back({plot.series.size() - 1, o.theta0_opt_deg, o.ehat_min});
    plot.series.back().label += ": " + FormatNumber("%.2f°", o.theta0_opt_deg) + (o.on_edge ? " (grid edge)" : "");
    const double vmax = AxisValue(o, "vmax");
    if (!motor || !std::isfinite(vmax)) continue;
    AddMotorLimits(plot, o, points, vmax, plot.series.size() > 1 || cells.size() > 1 ? " (" + s.label + ")" : "");
  }
  if (plot.series.empty()) throw PlotError(PlotPrefix(c) + ": no selected sample has a gait");
  if (motor) CheckMotorPlotHasLimits(plot, cells);
  return plot;
}

}  // namespace hopsweep::plot
