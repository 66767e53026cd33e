#include "client/report/error_rows.h"

#include <ostream>

namespace hopsweep::client::report {

using nlohmann::ordered_json;

std::vector<std::string> ErrorColumns(const analysis::ErrorTable& table) {
  std::vector<std::string> columns = {"model", "m", "k", "L", "h", "ge", "vmax", "theta0_opt_deg",
                                      "ehat_min", "error_bound_deg", "on_edge", "active_constraint"};
  for (const analysis::ErrorFormula& f : table.formulas) {
    columns.push_back("theta0_" + f.name + "_deg");
    columns.push_back("s_" + f.name);
  }
  return columns;
}

ordered_json ErrorRow(const analysis::ErrorTable& table, const std::vector<analysis::CellOptimum>& optima,
                      std::size_t cell) {
  const analysis::CellOptimum& o = optima[cell];
  // The motor's columns carry the number their text shows, as every table prints parameters.
  auto shown = [&](const char* column) -> ordered_json {
    const std::optional<double> v = analysis::ShownNumber(o, column);
    return v ? ordered_json(*v) : ordered_json(nullptr);
  };
  const model::RobotParams& r = o.params.robot;
  ordered_json row = {analysis::ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m,
                      shown("ge"), shown("vmax"), o.theta0_opt_deg, o.ehat_min, o.error_bound_deg,
                      o.on_edge ? "yes" : "no", analysis::ActiveConstraint(o)};
  const std::vector<analysis::FormulaError>& errors = table.cells[cell].formulas;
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

std::vector<std::string> SummaryColumns(const analysis::ErrorTable& table) {
  std::vector<std::string> columns = {"group", "cells"};
  for (const analysis::ErrorFormula& f : table.formulas) {
    for (const char* stat : {"mean", "spread", "max_abs"}) columns.push_back(f.name + "_" + stat);
  }
  return columns;
}

ordered_json SummaryRow(const analysis::ErrorGroup& group) {
  ordered_json row = {group.name, group.cells};
  for (const analysis::ErrorStatistics& s : group.formulas) {
    row.push_back(s.mean);
    row.push_back(s.spread);
    row.push_back(s.max_abs);
  }
  return row;
}

void PrintErrors(const analysis::ErrorTable& table, const std::vector<analysis::CellOptimum>& optima,
                 RowFormat format, const std::string& by, std::ostream& out) {
  RowPrinter printer(format, ErrorColumns(table), out);
  for (std::size_t i = 0; i < optima.size(); ++i) printer.Row(ErrorRow(table, optima, i));
  printer.Finish();
  if (format != RowFormat::kTable) return;
  out << "\nsummary of s (%)" << (by.empty() ? "" : " by " + by) << ":\n";
  RowPrinter summary(RowFormat::kTable, SummaryColumns(table), out);
  for (const analysis::ErrorGroup& group : table.groups) summary.Row(SummaryRow(group));
  summary.Finish();
}

}  // namespace hopsweep::client::report
