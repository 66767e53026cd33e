#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>

#include "client/analysis/cell_optima.h"
#include "client/command_error.h"
#include "client/commands.h"
#include "client/plot/figures.h"
#include "client/plot/plot_stream.h"
#include "coordinator/store/results_store.h"
#include "coordinator/store/where_filter.h"
#include "worker/model/analytic.h"
#include "worker/model/validation_error.h"

// hopsweep plot: reads a stored sweep (or a fit file), prepares plain data for client/plot and
// renders one figure. All input is checked before anything is drawn.

namespace hopsweep::client {
namespace {

using nlohmann::json;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kKinds = "one of curves|optimum|errors|motor|surface|residuals";
// A legend beyond this many curves is unreadable; the user narrows the cells with --where.
constexpr std::size_t kMaxCurves = 16;
// Contours of the analytic formula are evaluated on this many nodes per axis.
constexpr int kContourNodes = 41;

// Cell columns that can be heatmap axes, with their axis labels (SI units), in default order.
const std::vector<std::pair<std::string, std::string>>& NumericAxes() {
  static const std::vector<std::pair<std::string, std::string>> axes = {
      {"m", "m (kg)"}, {"k", "k (N/m)"}, {"L", "L (m)"}, {"h", "apex height h (m)"},
      {"Ib", "I#db#u (kg m²)"}, {"Il", "I#dl#u (kg m²)"}, {"b", "b (N s/m)"},
      {"g", "g (m/s²)"}, {"km", "k#dm#u (N m/A)"}, {"ge", "g#de#u (rad/m)"},
      {"r", "r (ohm)"}, {"vmax", "V#dmax#u (V)"}, {"rtol", "rtol"}, {"gait_tol", "gait_tol"}};
  return axes;
}

const std::vector<std::string>& CellColumns() {  // as in client/analysis/cell_optima.cc
  static const std::vector<std::string> columns = {
      "model", "touchdown", "m", "k", "L", "h", "Ib", "Il", "b", "g", "km", "ge", "r", "vmax",
      "rtol", "gait_tol", "integrator", "method"};
  return columns;
}

std::string AxisLabel(const std::string& name) {
  for (const auto& [n, label] : NumericAxes()) if (n == name) return label;
  return name;
}

std::string AllowedAxes(const std::vector<std::string>& names) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "|" : "") + names[i];
  return s;
}

using analysis::CellText;  // the text CellOptimum::cell holds, so samples match their cell

double Number(const store::ResultsStore::Cell& cell) {
  return cell && std::holds_alternative<double>(*cell) ? std::get<double>(*cell) : kNaN;
}

std::string Key(const std::map<std::string, std::string>& cell) {
  std::string key;
  for (const std::string& c : CellColumns()) key += (cell.count(c) ? cell.at(c) : "") + "|";
  return key;
}

double AxisValue(const analysis::CellOptimum& o, const std::string& axis) {
  return analysis::CellNumber(o, axis, kNaN);
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

struct SamplePoint {
  double theta_deg, ehat, v_peak;
  bool gait, motor_feasible;
};

// The selected cells of a sweep: their optima and their samples (those matching --where).
struct SweepData {
  std::vector<analysis::CellOptimum> optima;
  std::map<std::string, std::vector<SamplePoint>> samples;  // Key(cell) -> by theta0
};

SweepData Load(const PlotCommand& c) {
  if (c.db.empty()) throw CommandError("plot reads the results database: give --db PATH");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  if (!store.Sweep(c.sweep_id)) throw CommandError("unknown sweep id " + c.sweep_id + " (not in " + c.db + ")");
  const store::SqlFilter filter = store::CompileFilter(c.where, store::ResultsStore::QueryColumns());
  std::vector<std::size_t> cell_index;
  for (const std::string& col : CellColumns()) cell_index.push_back(store::ResultsStore::ColumnIndex(col));
  const std::size_t theta = store::ResultsStore::ColumnIndex("theta0_deg"),
                    ehat = store::ResultsStore::ColumnIndex("ehat"),
                    status = store::ResultsStore::ColumnIndex("status"),
                    feasible = store::ResultsStore::ColumnIndex("feasible_stance"),
                    v_peak = store::ResultsStore::ColumnIndex("v_peak");
  SweepData data;
  store.Query(c.sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& row) {
    std::string key;
    for (std::size_t i : cell_index) key += CellText(row[i]) + "|";
    const std::string s = CellText(row[status]);
    const bool gait = s == "ok" || s == "motor_saturates";
    data.samples[key].push_back({Number(row[theta]), Number(row[ehat]), Number(row[v_peak]), gait,
                                 s != "motor_saturates" && Number(row[feasible]) != 0.0});
  });
  for (auto& [key, points] : data.samples) {
    std::sort(points.begin(), points.end(),
              [](const SamplePoint& a, const SamplePoint& b) { return a.theta_deg < b.theta_deg; });
  }
  for (const analysis::CellOptimum& o : analysis::CellOptima(store, c.sweep_id)) {
    if (data.samples.count(Key(o.cell))) data.optima.push_back(o);
  }
  if (data.optima.empty()) {
    throw CommandError("sweep " + c.sweep_id + " has no cell with a gait" +
                       (c.where.empty() ? "" : " matching --where \"" + c.where + "\""));
  }
  return data;
}

// Cell columns taking more than one value over the selected cells, in CellColumns() order.
std::vector<std::string> Varying(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<std::string> out;
  for (const std::string& col : CellColumns()) {
    std::set<std::string> values;
    for (const auto& o : optima) values.insert(o.cell.at(col));
    if (values.size() > 1) out.push_back(col);
  }
  return out;
}

// "h = 0.57 m", "V_max = 48 V", "unlimited motor", "model full": a cell parameter for a legend.
std::string ParamText(const std::string& col, const std::string& v) {
  static const std::map<std::string, std::pair<std::string, std::string>> names = {
      {"m", {"m", " kg"}}, {"k", {"k", " N/m"}}, {"L", {"L", " m"}}, {"h", {"h", " m"}},
      {"b", {"b", " N s/m"}}, {"km", {"k#dm#u", " N m/A"}}, {"ge", {"g#de#u", " rad/m"}},
      {"r", {"r", " ohm"}}, {"vmax", {"V#dmax#u", " V"}}, {"g", {"g", " m/s²"}}};
  if (col == "vmax" && v.empty()) return "unlimited motor";
  if (col == "model" || col == "integrator" || col == "method" || col == "touchdown") return col + " " + v;
  const auto it = names.find(col);
  return it == names.end() ? col + " = " + v : it->second.first + " = " + v + it->second.second;
}

std::string CellLabel(const analysis::CellOptimum& o, const std::vector<std::string>& varying) {
  std::string label;
  for (const std::string& col : varying) label += (label.empty() ? "" : ", ") + ParamText(col, o.cell.at(col));
  return label.empty() ? "cell" : label;
}

// The parameters every selected cell shares, for a subtitle.
std::string Fixed(const analysis::CellOptimum& o, const std::vector<std::string>& varying, bool motor = false) {
  std::string s;
  std::vector<std::string> columns = {"model", "m", "k", "L", "h"};
  if (motor) columns.insert(columns.end(), {"ge", "vmax"});
  for (const std::string& col : columns) {
    if (std::find(varying.begin(), varying.end(), col) != varying.end()) continue;
    const std::string& v = o.cell.at(col);
    if (v.empty()) continue;
    s += (s.empty() ? "" : ", ") + ParamText(col, v);
  }
  return s;
}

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
  auto robot = [](const analysis::CellOptimum& o) {
    std::string key;
    for (const char* col : {"model", "m", "k", "L", "h", "Ib", "Il", "b", "g"}) {
      key += (o.cell.count(col) ? o.cell.at(col) : "") + "|";
    }
    return key;
  };
  std::set<std::string> limited;
  for (const auto& o : optima) {
    if (o.cell.count("vmax") && !o.cell.at("vmax").empty()) limited.insert(robot(o));
  }
  std::vector<analysis::CellOptimum> out;
  for (const auto& o : optima) {
    if (limited.count(robot(o))) out.push_back(o);
  }
  return out.empty() ? optima : out;
}

plot::LinePlot Curves(const PlotCommand& c, const SweepData& data, bool motor) {
  const std::vector<analysis::CellOptimum> cells = motor ? MotorCells(data.optima) : data.optima;
  if (cells.size() > kMaxCurves) {
    throw CommandError("plot " + c.kind + ": " + std::to_string(cells.size()) +
                       " cells selected, at most " + std::to_string(kMaxCurves) +
                       " curves fit one plot; narrow them with --where");
  }
  const std::vector<std::string> varying = Varying(cells);
  plot::LinePlot plot;
  plot.title = motor ? "Motor-limited optimum (cf. paper Fig. 6)" : "Energy per metre along #gh#d0#u (cf. paper Fig. 3)";
  const std::string fixed = Fixed(cells[0], varying, motor);
  plot.subtitle = "sweep " + c.sweep_id + (fixed.empty() ? "" : ": " + fixed);
  plot.x_label = "touchdown angle #gh#d0#u (deg)";
  plot.y_label = "energy per metre ê (J/m)";
  plot.points_label = motor ? "optimum (motor-feasible)" : "optimum (refined)";
  plot.shaded_label = "motor saturates (V > V#dmax#u)";
  for (const auto& o : cells) {
    const std::vector<SamplePoint>& points = data.samples.at(Key(o.cell));
    plot::Series s = Curve(points, CellLabel(o, varying));
    if (s.x.empty()) continue;
    // SLIP and full model often coincide: the full model is dashed so both stay visible.
    s.dashed = o.model == "full" && std::find(varying.begin(), varying.end(), "model") != varying.end();
    plot.series.push_back(s);
    plot.points.push_back({plot.series.size() - 1, o.theta0_opt_deg, o.ehat_min});
    plot.series.back().label += ": " + Format("%.2f°", o.theta0_opt_deg) + (o.on_edge ? " (grid edge)" : "");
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
    if (crit) plot.markers.push_back({*crit, "#gh#d0,crit#u simulated = " + Format("%.2f°", *crit) + tag});
    model::RobotParams robot;
    robot.mass_kg = o.m;
    robot.stiffness_N_per_m = o.k;
    robot.leg_length_m = o.L;
    robot.gravity_m_per_s2 = o.g;
    robot.damping_N_s_per_m = AxisValue(o, "b");
    model::MotorParams motor_params;
    motor_params.torque_constant_Nm_per_A = AxisValue(o, "km");
    motor_params.transmission_rad_per_m = AxisValue(o, "ge");
    motor_params.resistance_ohm = AxisValue(o, "r");
    motor_params.max_voltage_V = vmax;
    if (const auto eq36 = model::CriticalAngleEq36(robot, motor_params, o.h)) {
      plot.markers.push_back({*eq36 / kDeg, "#gh#d0,crit#u Eq. (36)+(48) = " + Format("%.2f°", *eq36 / kDeg) + tag});
    }
  }
  if (plot.series.empty()) throw CommandError("plot " + c.kind + ": no selected sample has a gait");
  if (motor && plot.shaded.empty() && plot.markers.empty()) {
    bool limited = false;
    for (const auto& o : cells) limited = limited || std::isfinite(AxisValue(o, "vmax"));
    if (!limited) {
      throw CommandError("plot motor: no selected cell has a voltage limit (column vmax is empty); "
                         "the motor plot needs a sweep with V_max");
    }
  }
  return plot;
}

std::pair<std::string, std::string> HeatmapAxes(const PlotCommand& c, const std::vector<std::string>& varying,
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
    throw CommandError("plot " + c.kind + " needs two axes, but " +
                       (varying.empty() ? std::string("no axis varies") : "only " + AllowedAxes(varying).substr(7) + " varies") +
                       (allowed.empty() ? std::string() : ": give --x and --y (" + AllowedAxes(allowed) + ")"));
  }
  if (x == y) throw model::ValidationError("--y", y, "an axis other than --x " + x);
  return {x, y};
}

// A heatmap of one value per selected cell over two cell axes; every other cell column must
// take one value.
plot::Grid CellGrid(const PlotCommand& c, const SweepData& data, const std::string& x, const std::string& y,
                    const std::function<double(const analysis::CellOptimum&)>& value) {
  for (const std::string& col : Varying(data.optima)) {
    if (col == x || col == y) continue;
    std::set<std::string> values;
    for (const auto& o : data.optima) values.insert(o.cell.at(col).empty() ? "none" : o.cell.at(col));
    std::string list;
    for (const std::string& v : values) list += (list.empty() ? "" : ", ") + v;
    throw CommandError("plot " + c.kind + " over " + x + " and " + y + ": column " + col + " takes " +
                       std::to_string(values.size()) + " values (" + list + "); fix it with --where, e.g. --where \"" +
                       col + " = " + (col == "model" || col == "integrator" || col == "method" || col == "touchdown" ? "'" + *values.begin() + "'" : *values.begin()) + "\"");
  }
  std::vector<plot::GridPoint> points;
  for (const auto& o : data.optima) {
    const double vx = AxisValue(o, x), vy = AxisValue(o, y);
    if (!std::isfinite(vx) || !std::isfinite(vy)) {
      throw CommandError("plot " + c.kind + ": axis " + (std::isfinite(vx) ? y : x) + " has no value in some cells");
    }
    points.push_back({vx, vy, value(o)});
  }
  return plot::AssembleGrid(points);
}

model::RobotParams Robot(const analysis::CellOptimum& o) {
  model::RobotParams robot;
  robot.mass_kg = o.m;
  robot.stiffness_N_per_m = o.k;
  robot.leg_length_m = o.L;
  robot.gravity_m_per_s2 = o.g;
  return robot;
}

double Eq41Deg(const analysis::CellOptimum& o) {
  const auto an = model::PrefactorFreeOptimum(Robot(o), o.h);
  return an ? model::kPrefactorEq41 * *an / kDeg : kNaN;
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
  auto set_axis = [](analysis::CellOptimum& o, const std::string& axis, double v) {
    if (axis == "m") o.m = v;
    if (axis == "k") o.k = v;
    if (axis == "L") o.L = v;
    if (axis == "h") o.h = v;
    if (axis == "g") o.g = v;
  };
  for (double vx : set.field.x) {
    for (double vy : set.field.y) {
      analysis::CellOptimum o = base;
      set_axis(o, x, vx);
      set_axis(o, y, vy);
      const double z = Eq41Deg(o);
      if (!std::isfinite(z)) return std::nullopt;  // h <= L somewhere: the formula does not apply
      set.field.z.push_back(z);
    }
  }
  set.label = "Eq. (41)";
  return set;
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

// Axis labels, and k shown in kN/m (PLplot would otherwise print a x10^4 exponent).
void DisplayAxes(plot::Heatmap& map, const std::string& x, const std::string& y) {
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

plot::Heatmap CellHeatmap(const PlotCommand& c, const SweepData& data) {
  std::vector<std::string> allowed;
  for (const auto& [name, label] : NumericAxes()) allowed.push_back(name);
  const auto [x, y] = HeatmapAxes(c, Varying(data.optima), allowed);
  plot::Heatmap map;
  const std::string fixed = Fixed(data.optima[0], {x, y});
  if (c.kind == "optimum") {
    map.field = CellGrid(c, data, x, y, [](const analysis::CellOptimum& o) { return o.theta0_opt_deg; });
    map.title = "Energy-optimal touchdown angle #gh#d0,opt#u";
    map.z_label = "#gh#d0,opt#u (deg)";
    map.value_format = "%.2f°";
    map.contours = Eq41Contours(data.optima[0], map.field, x, y);
    if (map.contours) {
      const auto range = plot::FiniteRange(map.field.z);
      map.contours->levels = RoundLevels(range->first - 2, range->second + 2);
    }
    map.subtitle = "sweep " + c.sweep_id + (fixed.empty() ? "" : ": " + fixed) +
                   (map.contours ? " · red: Eq. (41) 1.2 (m g h#dd#u/(k L²))#u1/4#d" : " · no Eq. (41): h <= L in part of the range");
  } else {
    map.field = CellGrid(c, data, x, y, [](const analysis::CellOptimum& o) {
      const double an = Eq41Deg(o);
      return std::isfinite(an) ? 100.0 * (o.theta0_opt_deg - an) / o.theta0_opt_deg : kNaN;
    });
    map.title = "Relative error of Eq. (41): s = (#gh#dnum#u - #gh#d41#u)/#gh#dnum#u";
    map.z_label = "s (%)";
    map.value_format = "%.2f %%";
    map.subtitle = "sweep " + c.sweep_id + (fixed.empty() ? "" : ": " + fixed) + " · grey: no cell (or h <= L)";
  }
  DisplayAxes(map, x, y);
  return map;
}

// --- fit files (format: docs/plots.md, written by `hopsweep fit --out`) ---

json LoadFit(const PlotCommand& c) {
  if (c.fit_path.empty()) throw CommandError("plot " + c.kind + " draws a fit: give --fit FILE (from hopsweep fit --out)");
  std::ifstream in(c.fit_path);
  if (!in) throw CommandError("cannot read fit file " + c.fit_path);
  json fit = json::parse(in, nullptr, false);
  if (fit.is_discarded() || !fit.is_object() || fit.value("format", "") != "hopsweep-fit") {
    throw CommandError("fit file " + c.fit_path + " is not a hopsweep-fit JSON file");
  }
  if (fit.value("version", 0) != 1) throw CommandError("fit file " + c.fit_path + ": unsupported version (expected 1)");
  if (fit.contains("sweep_id") && fit["sweep_id"].is_string() && fit["sweep_id"] != c.sweep_id) {
    throw CommandError("fit file " + c.fit_path + " is for sweep " + fit["sweep_id"].get<std::string>() + ", not " + c.sweep_id);
  }
  return fit;
}

plot::Heatmap SurfaceHeatmap(const PlotCommand& c, const json& fit) {
  if (fit.value("fit", "") != "surface" || !fit.contains("surface")) {
    throw CommandError("fit file " + c.fit_path + " holds a '" + fit.value("fit", "?") +
                       "' fit; the surface plot needs one from hopsweep fit --model surface");
  }
  const json& surface = fit["surface"];
  std::vector<std::string> names, varying;
  std::vector<std::vector<double>> nodes;
  for (const json& axis : surface.at("axes")) {
    names.push_back(axis.at("name").get<std::string>());
    nodes.push_back(axis.at("nodes").get<std::vector<double>>());
    if (nodes.back().size() > 1) varying.push_back(names.back());
  }
  const std::vector<double> correction = surface.at("correction").get<std::vector<double>>();
  std::size_t total = 1;
  for (const auto& n : nodes) total *= n.size();
  if (correction.size() != total) {
    throw CommandError("fit file " + c.fit_path + ": surface has " + std::to_string(correction.size()) +
                       " correction values for " + std::to_string(total) + " nodes");
  }
  const auto [x, y] = HeatmapAxes(c, varying, names);
  const std::size_t ix = static_cast<std::size_t>(std::find(names.begin(), names.end(), x) - names.begin());
  const std::size_t iy = static_cast<std::size_t>(std::find(names.begin(), names.end(), y) - names.begin());
  std::vector<std::size_t> index(names.size());  // other axes at their middle node
  std::string at;
  for (std::size_t a = 0; a < names.size(); ++a) {
    index[a] = nodes[a].size() / 2;
    if (a != ix && a != iy && nodes[a].size() > 1) at += ", " + names[a] + " = " + Format("%g", nodes[a][index[a]]) + " (middle node)";
  }
  std::vector<plot::GridPoint> points;
  for (std::size_t i = 0; i < nodes[ix].size(); ++i) {
    for (std::size_t j = 0; j < nodes[iy].size(); ++j) {
      index[ix] = i;
      index[iy] = j;
      std::size_t flat = 0;  // row-major, last axis fastest
      for (std::size_t a = 0; a < names.size(); ++a) flat = flat * nodes[a].size() + index[a];
      points.push_back({nodes[ix][i], nodes[iy][j], correction[flat]});
    }
  }
  plot::Heatmap map;
  map.field = plot::AssembleGrid(points);
  map.title = "Fitted correction factor c (#gh#d0,opt#u = c (m g h#dd#u/(k L²))#u1/4#d)";
  map.subtitle = "sweep " + c.sweep_id + ", model " + surface.value("physics_model", "?") + at +
                 Format(", #gl = %.3g", surface.value("lambda", kNaN)) +
                 Format(", leave-one-out rms %.3g %%", 100 * surface.value("loo_rms_relative", kNaN));
  DisplayAxes(map, x, y);
  map.z_label = "correction factor c";
  map.value_format = "%.3f";
  return map;
}

plot::Heatmap ResidualHeatmap(const PlotCommand& c, const json& fit) {
  if (!fit.contains("residuals") || fit["residuals"].empty()) throw CommandError("fit file " + c.fit_path + " has no residuals");
  const std::string physics = fit.contains("surface") ? fit["surface"].value("physics_model", "") : "";
  std::vector<std::string> axes;  // numeric residual keys other than the results
  std::map<std::string, std::set<double>> values;
  for (const json& r : fit["residuals"]) {
    for (const auto& [key, v] : r.items()) {
      if (!v.is_number() || key == "theta_num_deg" || key == "theta_fit_deg" || key == "relative") continue;
      if (!values.count(key)) axes.push_back(key);
      values[key].insert(v.get<double>());
    }
  }
  auto rank = [](const std::string& a) {  // m, k, L, h, ... first, as for cells
    const auto& n = NumericAxes();
    return std::find_if(n.begin(), n.end(), [&](const auto& e) { return e.first == a; }) - n.begin();
  };
  std::stable_sort(axes.begin(), axes.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  std::vector<std::string> varying;
  for (const std::string& a : axes) if (values[a].size() > 1) varying.push_back(a);
  const auto [x, y] = HeatmapAxes(c, varying, axes);
  std::map<std::pair<double, double>, double> worst;  // max |relative| per (x, y)
  bool collapsed = false;
  for (const json& r : fit["residuals"]) {
    if (!physics.empty() && r.value("model", physics) != physics) continue;
    if (!r.contains(x) || !r.contains(y)) continue;
    const double s = 100.0 * r.value("relative", kNaN);
    const auto key = std::pair{r[x].get<double>(), r[y].get<double>()};
    auto it = worst.find(key);
    if (it == worst.end()) worst[key] = s;
    else { collapsed = true; if (std::abs(s) > std::abs(it->second)) it->second = s; }
  }
  std::vector<plot::GridPoint> points;
  for (const auto& [key, s] : worst) points.push_back({key.first, key.second, s});
  plot::Heatmap map;
  map.field = plot::AssembleGrid(points);
  map.title = "Residuals of the " + fit.value("fit", std::string("?")) + " fit: (#gh#dnum#u - #gh#dfit#u)/#gh#dnum#u";
  map.subtitle = "sweep " + c.sweep_id + (physics.empty() ? "" : ", model " + physics) +
                 Format(", rms %.3g %%", 100 * fit.value("rms_relative_residual", kNaN)) +
                 (collapsed ? " · cells differing in other axes: largest |residual| shown" : "");
  DisplayAxes(map, x, y);
  map.z_label = "relative residual (%)";
  map.value_format = "%.3f %%";
  return map;
}

}  // namespace

int RunPlot(const PlotCommand& c, std::ostream& out) {
  const std::set<std::string> kinds = {"curves", "optimum", "errors", "motor", "surface", "residuals"};
  if (!kinds.count(c.kind)) throw model::ValidationError("kind", c.kind, kKinds);
  if (!plot::DeviceForPath(c.out)) throw model::ValidationError("--out", c.out, "a file name ending in .png or .svg");
  std::size_t cells = 0;
  try {
    if (c.kind == "surface" || c.kind == "residuals") {
      const json fit = LoadFit(c);
      const plot::Heatmap map = c.kind == "surface" ? SurfaceHeatmap(c, fit) : ResidualHeatmap(c, fit);
      cells = map.field.z.size();
      plot::Render(map, c.out);
    } else {
      const SweepData data = Load(c);
      cells = data.optima.size();
      if (c.kind == "curves" || c.kind == "motor") plot::Render(Curves(c, data, c.kind == "motor"), c.out);
      else plot::Render(CellHeatmap(c, data), c.out);
    }
  } catch (const plot::PlotError& e) {
    throw CommandError("plot " + c.kind + ": " + e.what());
  } catch (const json::exception& e) {
    throw CommandError("fit file " + c.fit_path + ": " + e.what());
  }
  out << "wrote " << c.out << " (" << c.kind << ", " << cells << (c.kind == "surface" ? " nodes" : " cells") << ")\n";
  return 0;
}

}  // namespace hopsweep::client
