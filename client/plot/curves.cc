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


plot::Series Curve(const std::vector<SamplePoint>& points, std::string label) {
  plot::Series s;
  s.label = std::move(label);
  for (const SamplePoint& p : points) {
    if (!p.gait || !std::isfinite(p.ehat)) continue;
    s.x.push_back(p.theta_deg);
    s.y.push_back(p.ehat);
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
  for (const auto& o : cells) {
    const std::vector<SamplePoint>& points = SamplesOf(data, o);
    plot::Series s = Curve(points, CellLabel(o, varying));
    if (s.x.empty()) continue;
    // SLIP and full model often coincide: the full model is dashed so both stay visible.
    s.dashed = o.params.model.kind == model::ModelKind::kFull && std::find(varying.begin(), varying.end(), "model") != varying.end();
    plot.series.push_back(s);
    plot.points.push_back({plot.series.size() - 1, o.theta0_opt_deg, o.ehat_min});
    plot.series.back().label += ": " + FormatNumber("%.2f°", o.theta0_opt_deg) + (o.on_edge ? " (grid edge)" : "");
    const double vmax = AxisValue(o, "vmax");
    if (!motor || !std::isfinite(vmax)) continue;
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
    const std::string tag = plot.series.size() > 1 || cells.size() > 1 ? " (" + s.label + ")" : "";
    if (crit) plot.markers.push_back({*crit, "#gh#d0,crit#u simulated = " + FormatNumber("%.2f°", *crit) + tag});
    if (const auto eq36 = model::CriticalAngleEq36(o.params.robot, o.params.motor, o.apex_height_m)) {
      plot.markers.push_back({*eq36 / model::kDegToRad,
                              "#gh#d0,crit#u Eq. (36)+(48) = " + FormatNumber("%.2f°", *eq36 / model::kDegToRad) + tag});
    }
  }
  if (plot.series.empty()) throw PlotError(PlotPrefix(c) + ": no selected sample has a gait");
  if (motor && plot.shaded.empty() && plot.markers.empty()) {
    bool limited = false;
    for (const auto& o : cells) limited = limited || std::isfinite(AxisValue(o, "vmax"));
    if (!limited) {
      throw PlotError("plot motor: no selected cell has a voltage limit (column vmax is empty); "
                         "the motor plot needs a sweep with V_max");
    }
  }
  return plot;
}

}  // namespace hopsweep::plot
