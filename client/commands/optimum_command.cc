#include <ostream>

#include "client/cli/command_error.h"
#include "client/commands/core_commands.h"
#include "client/output/report.h"
#include "client/output/sample_report.h"
#include "core/model/analytic.h"
#include "core/model/optimum.h"
#include "core/model/units.h"

namespace hopsweep::client {
namespace {

std::optional<double> Degrees(std::optional<double> rad) {
  if (!rad) return std::nullopt;
  return *rad * model::kRadToDeg;
}

// Relative error s = (theta_numeric - theta_analytic) / theta_numeric, in percent (Table 1).
std::optional<double> RelativeErrorPercent(double numeric, std::optional<double> analytic) {
  if (!analytic || numeric == 0.0) return std::nullopt;
  return 100.0 * (numeric - *analytic) / numeric;
}

void AddPrediction(Report& report, const char* key, const char* label, double numeric_rad,
                   std::optional<double> prediction_rad) {
  report.Add(std::string("theta0_") + key + "_deg", label, Degrees(prediction_rad), "deg");
  report.Add(std::string("s_") + key, std::string("  s = relative error"),
             RelativeErrorPercent(numeric_rad, prediction_rad), "%");
}

std::optional<double> Scaled(std::optional<double> value, double factor) {
  if (!value) return std::nullopt;
  return *value * factor;
}

// The self-stable set's start, the cheapest self-stable gait and what it costs over the
// optimum (docs/model.md §10); null without a stable gait in range, without an optimum, or
// with stability off.
void AddStability(Report& report, const model::OptimumResult* result) {
  const model::StableOptimum* stable = result && result->stable ? &*result->stable : nullptr;
  std::optional<bool> at_opt;
  std::optional<double> lambda;
  if (result && result->at_optimum.stability == model::StabilityStatus::kOk) {
    at_opt = result->at_optimum.self_stable;
    lambda = result->at_optimum.apex_eigenvalue;
  }
  report.Add("apex_eigenvalue_at_opt", "apex eigenvalue lambda at the optimum", lambda, "");
  report.AddBool("self_stable_at_opt", "optimum self-stable (|lambda| < 1)", at_opt);
  report.Add("theta0_stable_from_deg", "self-stable from theta0",
             stable ? Degrees(stable->theta0_stable_from_rad) : std::nullopt, "deg");
  report.Add("theta0_opt_stable_deg", "cheapest self-stable theta0",
             stable ? Degrees(stable->theta0_opt_stable_rad) : std::nullopt, "deg");
  report.Add("ehat_opt_stable", "  e_hat there", stable ? stable->ehat_opt_stable_J_per_m : std::nullopt, "J/m");
  report.Add("stable_premium_pct", "  premium over the optimum", stable ? stable->stable_premium_pct : std::nullopt, "%");
}

}  // namespace

Registered AddOptimumWith(CLI::App& sub, StoredOptimaRun stored) {
  auto c = std::make_shared<OptimumCommand>();
  AddRobotOptions(sub, c->robot);
  sub.add_flag("--json", c->json, "print one JSON object");
  sub.add_option("id", c->stored.sweep_id, "a stored sweep: print its optimum surface instead (needs --db)");
  sub.add_option("--db", c->stored.db, "results database of the sweep ID");
  sub.add_option("--by", c->stored.by, "with ID: best cell per value of these columns, e.g. m,k");
  sub.add_option("--format", c->stored.format, "with ID: table | csv | json");
  Registered r;
  r.run = [c, stored](std::ostream& out) {
    if (!c->stored.sweep_id.empty()) return stored(c->stored, out);
    if (!c->stored.db.empty()) throw CommandError("--db needs a sweep ID: hopsweep optimum ID --db PATH");
    return RunOptimum(*c, out);
  };
  r.elsewhere = [c, stored]() -> std::optional<Program> {
    if (c->stored.sweep_id.empty() || stored) return std::nullopt;
    return Program::kAnalysis;
  };
  return r;
}

int RunOptimum(const OptimumCommand& command, std::ostream& out) {
  const model::HopperParams params = ToParams(command.robot);
  const double h = command.robot.apex_height_m;
  model::ValidateApexHeight(params, h);

  model::Workspace workspace;
  const model::OptimumResult result = model::FindOptimum(params, h, workspace);
  const bool ok = result.status == model::OptimumStatus::kOk;
  const double numeric = result.theta0_opt_rad;
  const auto base = model::PrefactorFreeOptimum(params.robot, h);

  Report report;
  AddInputs(report, params, h, std::nullopt);
  report.AddText("status", "status", std::string(model::Name(result.status)));
  if (!result.message.empty()) report.AddText("message", "reason", result.message);
  report.Add("theta0_opt_deg", "numeric optimum theta0,opt",
             ok ? Degrees(numeric) : std::nullopt, "deg");
  report.Add("ehat_min", "e_hat at the optimum",
             ok ? std::optional(result.at_optimum.energy_per_metre_J_per_m) : std::nullopt, "J/m");
  report.Add("xdot0_opt", "apex speed at the optimum",
             ok ? std::optional(result.at_optimum.apex_speed_m_per_s) : std::nullopt, "m/s");
  report.AddBool("minimum_on_scan_edge", "minimum on the scan's edge", result.minimum_on_scan_edge);
  AddPrediction(report, "eq40", "prefactor-free (m g h_d/(k L^2))^(1/4)", numeric, base);
  AddPrediction(report, "eq40_printed", "Eq. (40) with 0.9824", numeric,
                Scaled(base, model::kPrefactorEq40));
  AddPrediction(report, "eq41", "Eq. (41) with 1.2", numeric, Scaled(base, model::kPrefactorEq41));
  AddPrediction(report, "consistent", "consistent re-derivation, 0.8605", numeric,
                Scaled(base, model::ConsistentPrefactor()));
  AddPrediction(report, "approx_exact", "exact minimiser of the paper's approx. e_hat", numeric,
                model::ApproximateModelOptimum(params.robot, h));
  if (params.motor.max_voltage_V) {
    report.Add("theta0_opt_unconstrained_deg", "unconstrained optimum",
               ok ? Degrees(result.theta0_unconstrained_rad) : std::nullopt, "deg");
    report.AddBool("motor_constraint_active", "motor constraint active",
                   result.motor_constraint_active);
    report.Add("theta0_crit_eq36_deg", "theta0,crit from Eqs. (36)+(48)",
               Degrees(model::CriticalAngleEq36(params.robot, params.motor, h)), "deg");
    report.Add("theta0_crit_sim_deg", "theta0,crit simulated (whole stance)",
               Degrees(result.theta0_crit_stance_rad), "deg");
    report.Add("theta0_crit_td_sim_deg", "theta0,crit simulated (touchdown test)",
               Degrees(result.theta0_crit_touchdown_rad), "deg");
  }
  AddStability(report, ok ? &result : nullptr);
  report.Add("samples", "samples evaluated", result.samples, "");
  report.AddList("defaults_used", "defaults used", DefaultsUsed(command.robot));
  out << (command.json ? report.ToJson().dump() + "\n" : report.ToTable());
  return ok ? 0 : 3;
}

Registered AddOptimum(CLI::App& sub) { return AddOptimumWith(sub, nullptr); }

}  // namespace hopsweep::client
