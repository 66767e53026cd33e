#include "client/report/tables.h"

#include <set>
#include <sstream>

#include "client/analysis/error_table.h"
#include "client/analysis/fits.h"
#include "client/analysis/error_rows.h"
#include "client/output/number_text.h"
#include "client/output/result_printer.h"
#include "client/report/html.h"

namespace hopsweep::client::report {
namespace {

using nlohmann::ordered_json;

const std::vector<std::string>& OptimaColumns() {
  static const std::vector<std::string> columns = {
      "model", "m", "k", "L", "h", "b", "km", "ge", "r", "vmax", "theta0_grid_deg", "theta0_opt_deg",
      "ehat_min", "error_bound_deg", "on_edge", "motor_limited", "points", "theta0_stable_from_deg",
      "theta0_opt_stable_deg", "ehat_opt_stable", "stable_premium_pct"};
  return columns;
}

// A cell's row of optima.csv: parameters as analysis::CellText shows them, results to 10 digits.
Row OptimaRow(const analysis::CellOptimum& o) {
  Row row;
  for (std::size_t i = 0; i < 10; ++i) row.push_back(analysis::CellText(o, OptimaColumns()[i]));
  for (double v : {o.theta0_grid_deg, o.theta0_opt_deg, o.ehat_min, o.error_bound_deg}) {
    row.push_back(NumberText("%.10g", v));
  }
  row.push_back(o.on_edge ? "yes" : "no");
  row.push_back(o.motor_limited ? "yes" : "no");
  row.push_back(std::to_string(o.points));
  // Self-stability (analysis/cell_optima.h), empty where there is none.
  for (const std::optional<double>& v : {o.theta0_stable_from_deg, o.theta0_opt_stable_deg, o.ehat_opt_stable,
                                         o.stable_premium_pct}) {
    row.push_back(v ? NumberText("%.10g", *v) : "");
  }
  return row;
}

std::string Csv(const std::vector<std::string>& columns, const std::vector<Row>& rows) {
  std::ostringstream out;
  RowPrinter printer(RowFormat::kCsv, columns, out);
  for (const Row& row : rows) printer.Row(ordered_json(row));
  printer.Finish();
  return out.str();
}

std::string SummaryTables(const std::vector<analysis::CellOptimum>& optima) {
  std::set<std::string> heights;
  for (const auto& o : optima) heights.insert(analysis::CellText(o, "h"));
  std::string html;
  for (const std::string& by : heights.size() > 1 ? std::vector<std::string>{"", "h"} : std::vector<std::string>{""}) {
    const analysis::ErrorTable table = analysis::ComputeErrors(optima, by);
    std::vector<Row> rows;
    for (const analysis::ErrorGroup& group : table.groups) rows.push_back(SummaryRow(group));
    html += Heading(3, "Summary of s (%)" + (by.empty() ? "" : " by " + by)) + HtmlTable(SummaryColumns(table), rows);
  }
  return html;
}

}  // namespace

std::string SummarySection(const ReportData& d) {
  std::string html = Heading(1, "Sweep " + d.sweep.id);
  html += HtmlTable({"id", "name", "state", "points", "done", "without gait", "gait cells"},
                    {{d.sweep.id, d.sweep.name, std::string(protocol::Name(d.sweep.state)), d.sweep.total,
                      d.counts.done, d.counts.failed, d.optima.size()}});
  if (!d.sweep.message.empty()) html += Note(d.sweep.message);
  return html + Heading(2, "Spec") + Preformatted(d.sweep.spec_text);
}

std::string OptimaCsv(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<Row> rows;
  for (const auto& o : optima) rows.push_back(OptimaRow(o));
  return Csv(OptimaColumns(), rows);
}

std::string OptimaSection(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<Row> rows;
  for (const auto& o : optima) rows.push_back(OptimaRow(o));
  return Heading(2, "Per-cell optima") +
         Note("theta0_opt: best grid point refined by the parabola through its neighbours; with V_max, "
              "motor-feasible points only.") +
         HtmlTable(OptimaColumns(), rows);
}

std::string ErrorsSection(const std::vector<analysis::CellOptimum>& optima, std::string& csv) {
  std::string html = Heading(2, "Errors of the paper's formulas (cf. Table 1)");
  try {
    const analysis::ErrorTable table = analysis::ComputeErrors(optima, "");
    std::vector<Row> rows;
    for (std::size_t i = 0; i < optima.size(); ++i) rows.push_back(ErrorRow(table, optima, i));
    csv = Csv(ErrorColumns(table), rows);
    return html + Note("s = (theta_num - theta_formula)/theta_num, in %.") + HtmlTable(ErrorColumns(table), rows) +
           SummaryTables(optima);
  } catch (const analysis::FitError& e) {
    csv.clear();
    return html + Note(std::string("not computed: ") + e.what());
  }
}

std::string FitsSection(const std::vector<analysis::CellOptimum>& optima) {
  const std::vector<analysis::FitPoint> points = analysis::FitPointsOf(optima);  // as `hopsweep fit` builds them
  std::string html = Heading(2, "Correction-factor fits (SuiteSparseQR)") +
                     Note("Against the prefactor-free (m g h_d/(k L²))^(1/4), over " +
                          std::to_string(points.size()) + " cells; the paper's Eq. (41) uses 1.2.");
  auto solver = analysis::LeastSquaresSolver::Create(analysis::LeastSquaresSolver::Kind::kSuiteSparseQR);
  for (const auto& [name, fitter] : {std::pair{"global", &analysis::FitGlobalFactor}, std::pair{"powerlaw", &analysis::FitPowerLaw}}) {
    html += Heading(3, name);
    try {
      const analysis::Fit fit = fitter(points, *solver);
      std::vector<Row> rows;
      for (std::size_t j = 0; j < fit.names.size(); ++j) {
        rows.push_back({fit.names[j], NumberText("%.6g", fit.values[j]), NumberText("%.2g", fit.stderrs[j])});
      }
      html += HtmlTable({"coefficient", "value", "stderr"}, rows);
      html += Note(NumberText("relative residual of theta0,opt: rms %.3g %%", 100 * fit.rms_relative_residual) +
                   NumberText(", max %.3g %%", 100 * fit.max_abs_relative_residual));
      for (const std::string& d : fit.dropped) html += Note("not fitted: " + d);
    } catch (const analysis::FitError& e) {
      html += Note(std::string("not fitted: ") + e.what());
    }
  }
  return html;
}

}  // namespace hopsweep::client::report
