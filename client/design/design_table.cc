#include "client/design/design_table.h"

#include "client/design/design_json.h"

namespace hopsweep::design {

std::vector<std::vector<nlohmann::ordered_json>> BestDesignRows(const DesignSpec& spec, const DesignRun& run) {
  std::vector<std::vector<nlohmann::ordered_json>> rows;
  if (!run.best) return rows;
  const Evaluation& b = run.evaluations[*run.best];
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    rows.push_back({spec.variables[i].name, b.x[i], std::string(spec.variables[i].field->unit)});
  }
  rows.push_back({"theta0", b.theta0_deg, "deg"});
  rows.push_back({"e_hat", b.objective_J_per_m, "J/m"});
  rows.push_back({"lambda", b.apex_eigenvalue, ""});
  rows.push_back({"forward speed", b.speed_m_per_s, "m/s"});
  if (b.voltage_margin_V) rows.push_back({"voltage margin", *b.voltage_margin_V, "V"});
  std::string active;
  for (const std::string& a : b.active_constraints) active += (active.empty() ? "" : ", ") + a;
  rows.push_back({"active constraints", active.empty() ? "none" : active, ""});
  return rows;
}

std::string DesignSummary(const DesignSpec& spec, const DesignRun& run) {
  return DesignRunToJson(spec, run)["message"].get<std::string>() + "; minimised " + std::string(Name(spec.objective)) +
         " over " + std::to_string(run.evaluations.size()) + " evaluations (" + run.stop + ")";
}

}  // namespace hopsweep::design
