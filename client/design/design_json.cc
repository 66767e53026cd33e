#include "client/design/design_json.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace hopsweep::design {
namespace {

nlohmann::json Params(const DesignSpec& spec, const Evaluation& e) {
  nlohmann::json p = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.variables.size(); ++i) p[spec.variables[i].name] = e.x[i];
  return p;
}

nlohmann::json OrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json Front(const DesignSpec& spec, const DesignRun& run, const std::vector<std::size_t>& front) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i : front) {
    const Evaluation& e = run.evaluations[i];
    out.push_back({{"params", Params(spec, e)},
                   {"ehat", e.objective_J_per_m},
                   {"speed_m_per_s", e.speed_m_per_s},
                   {"stability_margin", OrNull(e.stability_margin)},
                   {"theta0_deg", e.theta0_deg}});
  }
  return out;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::string NoFeasibleMessage(const DesignRun& run) {
  std::string why = run.evaluations.empty() ? "" : "; first: " + run.evaluations.front().verdict;
  return "no evaluated design is feasible (" + std::to_string(run.evaluations.size()) + " evaluated" + why + ")";
}

nlohmann::json DesignRunToJson(const DesignSpec& spec, const DesignRun& run) {
  nlohmann::json j;
  j["name"] = spec.base.name;
  j["objective"] = std::string(Name(spec.objective));
  std::size_t feasible = 0;
  long samples = 0;
  nlohmann::json trace = nlohmann::json::array();
  for (const Evaluation& e : run.evaluations) {
    feasible += e.feasible ? 1 : 0;
    samples += e.samples;
    trace.push_back({{"params", Params(spec, e)},
                     {"feasible", e.feasible},
                     {"verdict", e.verdict},
                     {"ehat", e.feasible ? nlohmann::json(e.objective_J_per_m) : nlohmann::json(nullptr)},
                     {"theta0_deg", e.theta0_deg}});
  }
  if (run.best) {
    const Evaluation& b = run.evaluations[*run.best];
    j["best"] = {{"params", Params(spec, b)},
                 {"theta0_deg", b.theta0_deg},
                 {"ehat", b.objective_J_per_m},
                 {"apex_eigenvalue", b.apex_eigenvalue},
                 {"stability_margin", OrNull(b.stability_margin)},
                 {"speed_m_per_s", b.speed_m_per_s},
                 {"voltage_margin_V", b.voltage_margin_V ? nlohmann::json(*b.voltage_margin_V) : nlohmann::json(nullptr)},
                 {"active_constraints", b.active_constraints}};
    j["message"] = "best of " + std::to_string(feasible) + " feasible designs";
  } else {
    j["best"] = nullptr;
    j["message"] = NoFeasibleMessage(run);
  }
  j["evaluations"] = run.evaluations.size();
  j["feasible_evaluations"] = feasible;
  j["scan_evaluations"] = run.scan_evaluations;
  j["optimum_evaluations"] = run.optimum_evaluations;
  j["samples"] = samples;
  j["stop"] = run.stop;
  j["pareto"] = {{"speed", Front(spec, run, run.pareto_speed)},
                 {"stability", Front(spec, run, run.pareto_stability)}};
  nlohmann::json convergence = nlohmann::json::array();
  for (double v : run.best_so_far) convergence.push_back(OrNull(v));
  j["convergence"] = convergence;
  j["trace"] = trace;
  return j;
}

std::string DesignRunToText(const DesignSpec& spec, const DesignRun& run) {
  std::ostringstream out;
  out << "design " << spec.base.name << ": minimise " << Name(spec.objective) << "\n";
  std::size_t feasible = 0;
  for (const Evaluation& e : run.evaluations) feasible += e.feasible ? 1 : 0;
  out << "  evaluations        " << run.evaluations.size() << " (" << run.scan_evaluations << " in the scan, "
      << run.optimum_evaluations << " to the optimum, " << feasible << " feasible)\n";
  out << "  search             " << run.stop << "\n";
  if (!run.best) {
    out << "  " << NoFeasibleMessage(run) << "\n";
    return out.str();
  }
  const Evaluation& b = run.evaluations[*run.best];
  out << "best design\n";
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const DesignVariable& v = spec.variables[i];
    out << "  " << v.name << std::string(v.name.size() < 19 ? 19 - v.name.size() : 1, ' ') << Num(b.x[i]) << " "
        << v.field->unit << "\n";
  }
  out << "  theta0             " << Num(b.theta0_deg) << " deg\n";
  out << "  e_hat              " << Num(b.objective_J_per_m) << " J/m\n";
  out << "  lambda             " << Num(b.apex_eigenvalue) << "\n";
  out << "  speed              " << Num(b.speed_m_per_s) << " m/s\n";
  if (b.voltage_margin_V) out << "  voltage margin     " << Num(*b.voltage_margin_V) << " V\n";
  std::string active;
  for (const std::string& a : b.active_constraints) active += (active.empty() ? "" : ", ") + a;
  out << "  active constraints " << (active.empty() ? "none" : active) << "\n";
  out << "pareto front (e_hat vs speed): " << run.pareto_speed.size() << " designs; (e_hat vs 1 - |lambda|): "
      << run.pareto_stability.size() << " designs\n";
  return out.str();
}

}  // namespace hopsweep::design
