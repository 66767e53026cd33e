#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fits.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/stored_sweep.h"
#include "client/output/result_printer.h"
#include "core/model/analytic.h"
#include "core/model/units.h"

// hopsweep errors: the paper's formulas against every cell's numeric optimum (cf. its Table 1).

namespace hopsweep::client {

using nlohmann::ordered_json;
using analysis::PrefactorFree;

Registered AddErrors(CLI::App& sub) {
  auto c = std::make_shared<AnalysisCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--format", c->format, "table | csv | json");
  sub.add_option("--by", c->by, "summarise per value of this column (e.g. h)");
  return Bind(c, RunErrors);
}

int RunErrors(const AnalysisCommand& c, std::ostream& out) {
  ParseRowFormat(c.format);  // a bad --format is named before the database is read
  return RunErrors(c, LoadOptima(c.db, c.sweep_id), out);
}

int RunErrors(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& optima, std::ostream& out) {
  const RowFormat format = ParseRowFormat(c.format);
  const auto points = analysis::FitPointsOf(optima);
  std::optional<double> fitted;
  if (points.size() >= 2) {
    auto solver = analysis::LeastSquaresSolver::Create(analysis::LeastSquaresSolver::Kind::kSuiteSparseQR);
    fitted = analysis::FitGlobalFactor(points, *solver).values[0];
  }
  struct Formula {
    std::string name;
    double factor;
  };
  std::vector<Formula> formulas = {{"prefactor_free", 1.0},
                                   {"eq40", model::kPrefactorEq40},
                                   {"eq41", model::kPrefactorEq41},
                                   {"consistent", model::ConsistentPrefactor()}};
  if (fitted) formulas.push_back({"fitted", *fitted});
  std::vector<std::string> columns = {"model", "m", "k", "L", "h", "ge", "vmax", "theta0_opt_deg",
                                      "ehat_min", "error_bound_deg", "on_edge", "active_constraint"};
  for (const auto& f : formulas) {
    columns.push_back("theta0_" + f.name + "_deg");
    columns.push_back("s_" + f.name);
  }
  RowPrinter printer(format, columns, out);
  std::map<std::string, std::vector<std::vector<double>>> groups;  // --by value -> s per formula
  for (const auto& o : optima) {
    auto number_or_null = [&](const std::string& column) -> ordered_json {
      const std::optional<double> v = analysis::ShownNumber(o, column);
      return v ? ordered_json(*v) : ordered_json(nullptr);
    };
    const model::RobotParams& r = o.params.robot;
    ordered_json row = {analysis::ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m,
                        number_or_null("ge"), number_or_null("vmax"),
                        o.theta0_opt_deg, o.ehat_min, o.error_bound_deg, o.on_edge ? "yes" : "no",
                        analysis::ActiveConstraint(o)};
    const auto an = PrefactorFree(o);
    std::vector<double> s_values;
    for (const auto& f : formulas) {
      if (!an) { row.push_back(nullptr); row.push_back(nullptr); continue; }
      const double theta = f.factor * *an / model::kDegToRad;
      const double s = 100.0 * (o.theta0_opt_deg - theta) / o.theta0_opt_deg;
      row.push_back(theta);
      row.push_back(s);
      s_values.push_back(s);
    }
    printer.Row(row);
    if (an) {
      const std::string group =
          c.by.empty() || !analysis::FindCellField(c.by) ? "all" : c.by + "=" + analysis::CellText(o, c.by);
      groups[group].push_back(s_values);
    }
  }
  printer.Finish();
  if (format == RowFormat::kTable) {
    // Summary rows: mean, spread (standard deviation) and max |s| of each formula, per group.
    out << "\nsummary of s (%)" << (c.by.empty() ? "" : " by " + c.by) << ":\n";
    std::vector<std::string> summary_columns = {"group", "cells"};
    for (const auto& f : formulas) {
      for (const char* stat : {"mean", "spread", "max_abs"}) summary_columns.push_back(f.name + "_" + stat);
    }
    RowPrinter summary(RowFormat::kTable, summary_columns, out);
    for (const auto& [group, rows] : groups) {
      ordered_json row = {group, rows.size()};
      for (std::size_t f = 0; f < formulas.size(); ++f) {
        double sum = 0, sq = 0, max_abs = 0;
        for (const auto& r : rows) {
          sum += r[f];
          sq += r[f] * r[f];
          max_abs = std::max(max_abs, std::abs(r[f]));
        }
        const double n = static_cast<double>(rows.size());
        const double mean = sum / n;
        row.push_back(mean);
        row.push_back(std::sqrt(std::max(0.0, sq / n - mean * mean)));
        row.push_back(max_abs);
      }
      summary.Row(row);
    }
    summary.Finish();
  }
  return 0;
}

}  // namespace hopsweep::client
