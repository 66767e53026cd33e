#include "client/design/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/model/sample_fields.h"
#include "core/model/units.h"

namespace hopsweep::design {
namespace {

using model::kDegToRad;
using model::kRadToDeg;

// A constraint is reported active (binding) within these of its limit: |lambda| within 1e-3 of
// 1 (the stable set's end is located to 1e-6 deg, where |lambda| - 1 is ~1e-7), a speed within
// 0.1 % of the minimum, a variable within the search's x tolerance of its bound.
constexpr double kActiveMargin = 1e-3;
constexpr double kActiveSpeed = 1e-3;
// The motor binds when the chosen gait's peak voltage is within 0.1 % of V_max: theta0,crit is
// located to a tenth of the search tolerance (margin ~1e-9 V), the stable set's end to 1e-6 deg.
constexpr double kActiveVoltage = 1e-3;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double Value(const SearchSample& s, std::string_view field) { return s.values[model::SampleFieldIndex(field)]; }

void FillFromSample(const SearchSample& s, CellOutcome& c) {
  c.theta0_deg = s.theta0_deg;
  c.ehat_J_per_m = Value(s, "ehat");
  c.stability_known = Value(s, "stability_computed") == 1.0;
  c.apex_eigenvalue = c.stability_known ? Value(s, "apex_eigenvalue") : 0.0;
  const double period = Value(s, "stance_time") + Value(s, "flight_time");
  c.speed_m_per_s = period > 0 ? (Value(s, "x_s") + Value(s, "x_f")) / period : 0;
}

bool StableAndHeld(const SearchSample& s) {
  return s.status == model::SampleStatus::kOk && Value(s, "stability_computed") == 1.0 && Value(s, "self_stable") == 1.0;
}

}  // namespace

model::OptimumOptions SearchOptions(const DesignSpec& spec) {
  const spec::AdaptiveTheta0& o = *spec.base.optimize;
  model::OptimumOptions options = model::AdaptiveOptimumOptions(
      o.from_deg * kDegToRad, o.to_deg * kDegToRad, o.tol_deg * kDegToRad, o.scan_step_deg * kDegToRad);
  options.stable_search = o.stable;
  return options;
}

SearchSample ToSearchSample(double theta0_rad, const model::Sample& sample) {
  SearchSample s;
  s.theta0_deg = theta0_rad * kRadToDeg;
  s.status = sample.status;
  const auto fields = model::SampleFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const double v = fields[i].get(sample);
    s.values.push_back(v);
  }
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (!model::FieldKnown(i, s.status, s.values)) s.values[i] = std::numeric_limits<double>::quiet_NaN();
  }
  return s;
}

CellOutcome OutcomeOf(const DesignSpec& spec, const model::HopperParams& params, const SearchSummary& summary,
                      const std::vector<SearchSample>& samples) {
  CellOutcome c;
  c.samples = static_cast<int>(samples.size());
  c.motor_binds = summary.motor_constraint_active;
  if (summary.status != model::OptimumStatus::kOk || samples.empty()) {
    c.reason = std::string(model::Name(summary.status));
    return c;
  }
  const spec::AdaptiveTheta0& o = *spec.base.optimize;
  const SearchSample* s = &samples.back();
  if (spec.objective == Objective::kEhatOptStable) {
    s = nullptr;
    for (const SearchSample& x : samples) {
      if (StableAndHeld(x) && (s == nullptr || Value(x, "ehat") < Value(*s, "ehat"))) s = &x;
    }
    if (s == nullptr) {
      c.reason = "no self-stable gait the motor can hold";
      return c;
    }
  }
  c.has_gait = true;
  FillFromSample(*s, c);
  if (params.motor.max_voltage_V) {
    c.max_voltage_V = *params.motor.max_voltage_V;
    c.voltage_margin_V = c.max_voltage_V - Value(*s, "v_peak");
  }
  c.on_range_edge = spec.objective == Objective::kEhatOpt
                        ? summary.on_scan_edge
                        : (c.theta0_deg <= o.from_deg || c.theta0_deg >= o.to_deg);
  return c;
}

Evaluation Judge(const DesignSpec& spec, std::vector<double> x, std::vector<CellOutcome> cells) {
  Evaluation e;
  e.x = std::move(x);
  e.cells = std::move(cells);
  const DesignConstraints& k = spec.constraints;
  auto fail = [&](std::size_t cell, const std::string& why) {
    if (!e.verdict.empty()) return;
    e.verdict = why + (e.cells.size() > 1 ? " (cell " + std::to_string(cell) + ")" : "");
  };
  double sum = 0;
  e.speed_m_per_s = INFINITY;
  e.stability_margin = INFINITY;
  bool stable_active = false, motor_active = false, speed_active = false;
  for (std::size_t i = 0; i < e.cells.size(); ++i) {
    const CellOutcome& c = e.cells[i];
    e.samples += c.samples;
    if (!c.has_gait) {
      fail(i, k.motor_feasible && c.reason == "motor_infeasible" ? "motor_feasible: the motor can hold no gait"
                                                                 : "no gait: " + c.reason);
      continue;
    }
    sum += c.ehat_J_per_m;
    e.speed_m_per_s = std::min(e.speed_m_per_s, c.speed_m_per_s);
    const double margin = c.stability_known ? 1 - std::abs(c.apex_eigenvalue) : -INFINITY;
    e.stability_margin = std::min(e.stability_margin, margin);
    if (c.voltage_margin_V) e.voltage_margin_V = std::min(e.voltage_margin_V.value_or(INFINITY), *c.voltage_margin_V);
    if (k.self_stable && !(margin > 0)) fail(i, "self_stable: |lambda| = " + Num(std::abs(c.apex_eigenvalue)) + " >= 1");
    if (margin < k.min_stability_margin) {
      fail(i, "min_margin: 1 - |lambda| = " + Num(margin) + " < " + Num(k.min_stability_margin));
    }
    if (k.min_speed_m_per_s > 0 && c.speed_m_per_s < k.min_speed_m_per_s) {
      fail(i, "min_speed: " + Num(c.speed_m_per_s) + " m/s < " + Num(k.min_speed_m_per_s) + " m/s");
    }
    if (k.theta0_within_bounds && c.on_range_edge) {
      fail(i, "theta0_within_bounds: theta0 = " + Num(c.theta0_deg) + " deg is on the [optimize] range's edge");
    }
    stable_active = stable_active || (k.self_stable && margin < kActiveMargin);
    const bool at_voltage_limit = c.voltage_margin_V && *c.voltage_margin_V < kActiveVoltage * c.max_voltage_V;
    motor_active = motor_active || (k.motor_feasible && (c.motor_binds || at_voltage_limit));
    speed_active = speed_active || (k.min_speed_m_per_s > 0 && c.speed_m_per_s < k.min_speed_m_per_s * (1 + kActiveSpeed));
  }
  if (!e.cells.empty()) {
    e.theta0_deg = e.cells[0].theta0_deg;
    e.apex_eigenvalue = e.cells[0].apex_eigenvalue;
  }
  e.feasible = e.verdict.empty() && !e.cells.empty();
  if (!e.feasible) return e;
  e.verdict = "feasible";
  e.objective_J_per_m = sum / static_cast<double>(e.cells.size());
  if (motor_active) e.active_constraints.push_back("motor_feasible");
  if (stable_active) e.active_constraints.push_back("self_stable");
  if (speed_active) e.active_constraints.push_back("min_speed");
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const DesignVariable& v = spec.variables[i];
    const double span = v.log ? std::log(v.to / v.from) : v.to - v.from;
    const double below = v.log ? std::log(e.x[i] / v.from) : e.x[i] - v.from;
    const double above = v.log ? std::log(v.to / e.x[i]) : v.to - e.x[i];
    if (below <= spec.search.xtol * span) e.active_constraints.push_back(v.name + " >= " + Num(v.from));
    if (above <= spec.search.xtol * span) e.active_constraints.push_back(v.name + " <= " + Num(v.to));
  }
  return e;
}

}  // namespace hopsweep::design
