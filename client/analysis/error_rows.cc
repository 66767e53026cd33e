#include "client/analysis/error_rows.h"


namespace hopsweep::analysis {

using nlohmann::ordered_json;

std::vector<std::string> ErrorColumns(const ErrorTable& table) {
  std::vector<std::string> columns = {"model", "m", "k", "L", "h", "ge", "vmax", "theta0_opt_deg",
                                      "ehat_min", "error_bound_deg", "on_edge", "active_constraint"};
  for (const ErrorFormula& f : table.formulas) {
    columns.push_back("theta0_" + f.name + "_deg");
    columns.push_back("s_" + f.name);
  }
  return columns;
}

ordered_json ErrorRow(const ErrorTable& table, const std::vector<CellOptimum>& optima,
                      std::size_t cell) {
  const CellOptimum& o = optima[cell];
  // The motor's columns carry the number their text shows, as every table prints parameters.
  auto shown = [&](const char* column) -> ordered_json {
    const std::optional<double> v = ShownNumber(o, column);
    return v ? ordered_json(*v) : ordered_json(nullptr);
  };
  const model::RobotParams& r = o.params.robot;
  ordered_json row = {ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m,
                      shown("ge"), shown("vmax"), o.theta0_opt_deg, o.ehat_min, o.error_bound_deg,
                      o.on_edge ? "yes" : "no", ActiveConstraint(o)};
  const std::vector<FormulaError>& errors = table.cells[cell].formulas;
  for (std::size_t f = 0; f < table.formulas.size(); ++f) {
    if (errors.empty()) {
      row.push_back(nullptr);
      row.push_back(nullptr);
    } else {
      row.push_back(errors[f].theta_deg);
      row.push_back(errors[f].s_percent);
    }
  }
  return row;
}

std::vector<std::string> SummaryColumns(const ErrorTable& table) {
  std::vector<std::string> columns = {"group", "cells"};
  for (const ErrorFormula& f : table.formulas) {
    for (const char* stat : {"mean", "spread", "max_abs"}) columns.push_back(f.name + "_" + stat);
  }
  return columns;
}

ordered_json SummaryRow(const ErrorGroup& group) {
  ordered_json row = {group.name, group.cells};
  for (const ErrorStatistics& s : group.formulas) {
    row.push_back(s.mean);
    row.push_back(s.spread);
    row.push_back(s.max_abs);
  }
  return row;
}

}  // namespace hopsweep::analysis
