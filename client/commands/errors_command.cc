#include <ostream>

#include "client/analysis/error_table.h"
#include "client/commands/analysis_commands.h"
#include "client/analysis/error_rows.h"
#include "client/output/result_printer.h"
#include "client/commands/stored_sweep.h"

// hopsweep errors: the paper's formulas against every cell's numeric optimum (cf. its Table 1).

namespace hopsweep::client {
namespace {

// Every cell's row; in a table, the summary rows follow (under "summary of s (%) [by BY]:").
void PrintErrors(const analysis::ErrorTable& table, const std::vector<analysis::CellOptimum>& optima,
                 RowFormat format, const std::string& by, std::ostream& out) {
  RowPrinter printer(format, analysis::ErrorColumns(table), out);
  for (std::size_t i = 0; i < optima.size(); ++i) printer.Row(analysis::ErrorRow(table, optima, i));
  printer.Finish();
  if (format != RowFormat::kTable) return;
  out << "\nsummary of s (%)" << (by.empty() ? "" : " by " + by) << ":\n";
  RowPrinter summary(RowFormat::kTable, analysis::SummaryColumns(table), out);
  for (const analysis::ErrorGroup& group : table.groups) summary.Row(analysis::SummaryRow(group));
  summary.Finish();
}

}  // namespace

Registered AddErrors(CLI::App& sub) {
  auto c = std::make_shared<AnalysisCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--format", c->format, "table | csv | json");
  sub.add_option("--by", c->by, "summarise per value of this column (e.g. h)");
  return Bind(c, RunErrors);
}

int RunErrors(const AnalysisCommand& c, std::ostream& out) {
  const RowFormat format = FormatFlag(c.format);  // a bad --format is named before the database is read
  const std::vector<analysis::CellOptimum> optima = LoadOptima(c.db, c.sweep_id);
  PrintErrors(analysis::ComputeErrors(optima, c.by), optima, format, c.by, out);
  return 0;
}

int RunErrors(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& optima, std::ostream& out) {
  const RowFormat format = FormatFlag(c.format);
  PrintErrors(analysis::ComputeErrors(optima, c.by), optima, format, c.by, out);
  return 0;
}

}  // namespace hopsweep::client
