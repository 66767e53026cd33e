#include "client/analysis/cell_optima.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <unordered_set>

#include "core/model/analytic.h"
#include "core/model/optimum.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/spec/sweep_spec.h"
#include "core/model/enum_names.h"

namespace hopsweep::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool SelfStable(const StabilityPoint& p) { return std::isfinite(p.eigenvalue) && std::abs(p.eigenvalue) < 1.0; }

struct GridPoint {
  double theta_deg;
  double ehat;
};

// One cell's stored samples, as the optimum needs them.
struct Line {
  CellOptimum info;                        // the cell; the optimum is filled in later
  std::vector<GridPoint> points;           // usable: a gait, and motor-feasible with a V_max
  std::optional<GridPoint> best_any_gait;  // ignoring the motor
  std::vector<StabilityPoint> stability;   // every stored point
  std::uint64_t first_idx = 0;             // the sweep index of the cell's first point
};

// A stored output; 0 for NULL, as a cell's feasibility test has always read a missing value.
double OrZero(double v) { return std::isnan(v) ? 0.0 : v; }

// Every stored point of the sweep, one cell's line at a time: `done` gets each line once it is
// complete, so only one line's points are held, however large the sweep. A cell's points come
// together (theta0 is the grid's fastest axis); a cell met again later is a repeat of the same
// parameters at the same angles (the cell id is the hash of every parameter but theta0) and is
// not counted twice.
// With `evaluations` (an adaptive sweep that located its stable set), a search's other samples
// go into the line's stability points only.
void ReadLines(store::ResultsStore& store, const std::string& sweep_id, bool evaluations,
               const std::function<void(Line&)>& done) {
  const std::size_t ehat = model::SampleFieldIndex("ehat"), feasible = model::SampleFieldIndex("feasible_stance"),
                    eigenvalue = model::SampleFieldIndex("apex_eigenvalue");
  std::optional<Line> line;
  std::unordered_set<std::int64_t> finished;
  bool repeat = false;
  store.ForEachSample(sweep_id, [&](const store::StoredCell& cell, const store::StoredSample& s) {
    if (!line || line->info.cell_id != cell.id) {
      if (line && !repeat) {
        finished.insert(line->info.cell_id);
        done(*line);
      }
      repeat = finished.count(cell.id) > 0;
      line.emplace();
      line->info.params = cell.params;
      line->info.apex_height_m = cell.gait.apex_height_m;
      line->info.cell_id = cell.id;
      line->info.cell_key = cell.key;
      line->info.motor_limited = cell.params.motor.max_voltage_V.has_value();
      line->first_idx = s.idx;
    }
    if (repeat) return;
    const bool gait = model::HasGait(s.status);
    const GridPoint point{s.theta0_deg, OrZero(s.values[ehat])};
    const bool usable = gait && (!line->info.motor_limited || OrZero(s.values[feasible]) != 0.0);
    // The store holds NULL (read as NaN) where no eigenvalue was computed.
    line->stability.push_back({s.theta0_deg, point.ehat, usable, gait ? s.values[eigenvalue] : kNaN});
    if (s.role == protocol::SampleRole::kEvaluation) return;  // a search's: its stability only
    if (usable) line->points.push_back(point);
    if (gait && (!line->best_any_gait || point.ehat < line->best_any_gait->ehat)) line->best_any_gait = point;
  }, std::nullopt, evaluations);
  if (line && !repeat) done(*line);
}

// The optimum of a grid line: the best usable point, refined by the parabola through its
// neighbours; none without a usable point.
std::optional<CellOptimum> GridOptimum(Line& line) {
  std::vector<GridPoint>& pts = line.points;
  if (pts.empty()) return std::nullopt;
  std::sort(pts.begin(), pts.end(), [](const GridPoint& a, const GridPoint& b) { return a.theta_deg < b.theta_deg; });
  const std::size_t best = static_cast<std::size_t>(
      std::min_element(pts.begin(), pts.end(), [](const GridPoint& a, const GridPoint& b) { return a.ehat < b.ehat; }) - pts.begin());
  CellOptimum o = line.info;
  o.points = static_cast<int>(pts.size());
  o.theta0_grid_deg = o.theta0_opt_deg = pts[best].theta_deg;
  o.ehat_min = pts[best].ehat;
  o.on_edge = best == 0 || best + 1 == pts.size();
  // The motor binds when the best point of all with a gait is one it cannot compensate.
  o.constraint_active = o.motor_limited && line.best_any_gait && line.best_any_gait->ehat < o.ehat_min;
  if (!o.on_edge) {
    if (const auto vertex = ParabolaMinimum(pts[best - 1].theta_deg, pts[best - 1].ehat, pts[best].theta_deg,
                                            pts[best].ehat, pts[best + 1].theta_deg, pts[best + 1].ehat)) {
      o.theta0_opt_deg = vertex->first;
      o.ehat_min = vertex->second;
    }
    o.error_bound_deg = std::abs(o.theta0_opt_deg - o.theta0_grid_deg);
  } else {
    const double step = pts.size() > 1 ? std::abs(pts[1].theta_deg - pts[0].theta_deg) : 0.0;
    o.error_bound_deg = step / 2;
  }
  return o;
}

// The optimum an adaptive search stored for its cell; none unless the search succeeded.
std::optional<CellOptimum> SearchOptimum(const Line& line, const std::map<std::uint64_t, store::SearchRow>& searches,
                                         double tol_deg) {
  const auto it = searches.find(line.first_idx);
  if (it == searches.end() || it->second.outcome.status != model::OptimumStatus::kOk || line.points.empty()) {
    return std::nullopt;
  }
  const protocol::SearchOutcome& outcome = it->second.outcome;
  CellOptimum o = line.info;
  o.adaptive = true;
  o.points = static_cast<int>(outcome.samples);
  o.theta0_grid_deg = o.theta0_opt_deg = line.points[0].theta_deg;
  o.ehat_min = line.points[0].ehat;
  // Brent (Boost.Math) stops with the minimum within about twice its tolerance; theta0,crit
  // is located to a tenth of it.
  o.error_bound_deg = outcome.motor_constraint_active ? tol_deg / 10 : 2 * tol_deg;
  o.on_edge = outcome.on_scan_edge;
  o.constraint_active = outcome.motor_constraint_active;
  return o;
}

// The search tolerance of an adaptive sweep (theta0 = "optimize"), deg; none for a grid.
std::optional<spec::AdaptiveTheta0> AdaptiveSearch(store::ResultsStore& store, const std::string& sweep_id) {
  const std::optional<store::SweepRow> sweep = store.Sweep(sweep_id);
  if (!sweep) return std::nullopt;
  const spec::SweepSpec spec = spec::ParseSpec(sweep->spec_text, sweep->name, {UINT64_MAX, UINT64_MAX});
  return spec.optimize;
}

}  // namespace

std::string ModelName(const CellOptimum& o) { return std::string(model::Name(o.params.model.kind)); }

std::optional<std::pair<double, double>> ParabolaMinimum(double x0, double y0, double x1, double y1,
                                                         double x2, double y2) {
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double curvature = (d12 - d01) / (x2 - x0);  // a of y = a x^2 + b x + c
  if (!(curvature > 0)) return std::nullopt;
  const double slope = d01 - curvature * (x0 + x1);  // b
  const double x = -slope / (2 * curvature);
  const double d = x - x1;
  return std::pair{x, y1 + (slope + 2 * curvature * x1) * d + curvature * d * d};
}

std::optional<double> PrefactorFree(const CellOptimum& o) {
  if (o.constraint_active) return std::nullopt;
  return model::PrefactorFreeOptimum(o.params.robot, o.apex_height_m);
}

namespace {
constexpr model::EnumNames<FitTarget, 3> kFitTargets = {{
    {FitTarget::kOptimum, "opt"},
    {FitTarget::kStableFrom, "stable_from"},
    {FitTarget::kOptStable, "opt_stable"},
}};
}  // namespace

std::string_view Name(FitTarget target) { return model::NameIn(kFitTargets, target); }
std::optional<FitTarget> ParseFitTarget(std::string_view name) { return model::ParseIn(kFitTargets, name); }

std::optional<double> TargetDeg(const CellOptimum& o, FitTarget target) {
  switch (target) {
    case FitTarget::kOptimum:
      return PrefactorFree(o) ? std::optional(o.theta0_opt_deg) : std::nullopt;
    case FitTarget::kStableFrom:
      // The motor does not move the boundary; the formula still needs h > L.
      if (!o.stable_boundary || !model::PrefactorFreeOptimum(o.params.robot, o.apex_height_m)) return std::nullopt;
      return o.theta0_stable_from_deg;
    case FitTarget::kOptStable:
      return PrefactorFree(o) ? o.theta0_opt_stable_deg : std::nullopt;
  }
  return std::nullopt;
}

std::vector<FitPoint> FitPointsOf(const std::vector<CellOptimum>& optima, FitTarget target) {
  std::vector<FitPoint> points;
  for (const auto& o : optima) {
    const auto num_deg = TargetDeg(o, target);
    if (!num_deg) continue;
    const double an = *model::PrefactorFreeOptimum(o.params.robot, o.apex_height_m);
    const model::RobotParams& r = o.params.robot;
    const model::MotorParams& motor = o.params.motor;
    points.push_back({*num_deg * model::kDegToRad, an, r.mass_kg, r.stiffness_N_per_m,
                      o.apex_height_m - r.leg_length_m, r.leg_length_m, motor.torque_constant_Nm_per_A,
                      motor.transmission_rad_per_m, motor.resistance_ohm});
  }
  return points;
}

void SetGridStability(std::vector<StabilityPoint> pts, CellOptimum& o) {
  o.theta0_stable_from_deg = o.theta0_opt_stable_deg = o.ehat_opt_stable = o.stable_premium_pct = std::nullopt;
  o.stable_boundary = false;
  std::sort(pts.begin(), pts.end(), [](const StabilityPoint& a, const StabilityPoint& b) { return a.theta_deg < b.theta_deg; });
  const auto first_stable = std::find_if(pts.begin(), pts.end(), SelfStable);
  if (first_stable == pts.end()) return;
  // The boundary is only as fine as the grid: |lambda| - 1 is interpolated linearly between
  // the last grid point that is not self-stable and the first that is (the model's own search
  // locates it to 1e-6 deg; here it is good to a fraction of the grid step, where |lambda| is
  // smooth). A stable first grid point starts the set at the grid's edge, as the model's scan
  // does; an unstable neighbour without an eigenvalue (no gait) leaves the stable point itself, which
  // is not a boundary the fits can use.
  o.theta0_stable_from_deg = first_stable->theta_deg;
  if (first_stable != pts.begin()) {
    const StabilityPoint& a = *(first_stable - 1);
    const StabilityPoint& b = *first_stable;
    if (std::isfinite(a.eigenvalue)) {
      const double ga = std::abs(a.eigenvalue) - 1.0, gb = std::abs(b.eigenvalue) - 1.0;  // ga >= 0 > gb
      o.theta0_stable_from_deg = a.theta_deg + (b.theta_deg - a.theta_deg) * ga / (ga - gb);
      o.stable_boundary = true;
    }
  }
  // The cheapest self-stable grid point the optimum could have been (usable: a gait the motor
  // can compensate, as for the optimum itself).
  const StabilityPoint* best = nullptr;
  for (const StabilityPoint& p : pts) {
    if (p.usable && SelfStable(p) && (!best || p.ehat < best->ehat)) best = &p;
  }
  if (!best) return;
  o.theta0_opt_stable_deg = best->theta_deg;
  o.ehat_opt_stable = best->ehat;
  if (o.ehat_min > 0) o.stable_premium_pct = 100.0 * (best->ehat / o.ehat_min - 1.0);
}

std::string ActiveConstraint(const CellOptimum& o) {
  if (o.constraint_active) return "motor";
  if (o.on_edge) return "range";
  return "none";
}

std::vector<CellOptimum> CellOptima(store::ResultsStore& store, const std::string& sweep_id) {
  const std::optional<spec::AdaptiveTheta0> search = AdaptiveSearch(store, sweep_id);
  const std::optional<double> adaptive_tol_deg = search ? std::optional<double>(search->tol_deg) : std::nullopt;
  // A search that located its stable set ([optimize] stable) stored the samples it took near
  // |lambda| = 1 among its evaluations: the cell's stable quantities come from all of them.
  const bool stable_search = search && search->stable;
  // An adaptive sweep stores one point per cell, at the optimum its search found.
  const std::map<std::uint64_t, store::SearchRow> searches =
      adaptive_tol_deg ? store.Searches(sweep_id) : std::map<std::uint64_t, store::SearchRow>{};
  std::vector<std::pair<std::string, CellOptimum>> listed;
  ReadLines(store, sweep_id, stable_search, [&](Line& line) {
    std::optional<CellOptimum> o = adaptive_tol_deg ? SearchOptimum(line, searches, *adaptive_tol_deg) : GridOptimum(line);
    if (o) o->stored_points = static_cast<int>(line.stability.size());
    if (o && (!o->adaptive || stable_search)) SetGridStability(std::move(line.stability), *o);
    if (o) listed.emplace_back(ListingKey(*o), *o);
  });
  std::stable_sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CellOptimum> out;
  for (auto& [key, o] : listed) out.push_back(std::move(o));
  return out;
}

}  // namespace hopsweep::analysis
