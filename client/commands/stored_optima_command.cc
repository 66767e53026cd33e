#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "client/analysis/cell_optima.h"
#include "client/cli/command_error.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/stored_sweep.h"
#include "client/output/result_printer.h"
#include "core/model/validation_error.h"

// `hopsweep optimum ID --db DB [--by COLUMNS]`: the optimum surface of a stored sweep. One row
// per cell (every parameter but theta0), or with --by one row per value of those columns, the
// best cell of each (minimising e_hat over theta0 and every column not listed).

namespace hopsweep::client {
namespace {

std::vector<std::string> SplitColumns(const std::string& list) {
  const std::vector<std::string> kCellColumns = analysis::RobotColumns();
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) continue;
    if (std::find(kCellColumns.begin(), kCellColumns.end(), item) == kCellColumns.end()) {
      std::string allowed;
      for (const auto& c : kCellColumns) allowed += (allowed.empty() ? "" : ", ") + c;
      throw model::ValidationError("by", item, "a list of cell columns from: " + allowed);
    }
    out.push_back(item);
  }
  return out;
}

}  // namespace

std::vector<analysis::CellOptimum> LoadOptima(const std::string& db, const std::string& sweep_id) {
  RequireDatabase(db, "analysis");
  store::ResultsStore store(db, store::ResultsStore::Access::kRead);
  RequireSweep(store, db, sweep_id);
  std::vector<analysis::CellOptimum> optima = analysis::CellOptima(store, sweep_id);
  if (optima.empty()) throw CommandError("sweep " + sweep_id + " has no cell with a gait");
  return optima;
}

int RunStoredOptima(const StoredOptimaCommand& c, std::ostream& out) {
  const RowFormat format = FormatFlag(c.format);
  const std::vector<std::string> by = SplitColumns(c.by);
  std::vector<analysis::CellOptimum> optima = LoadOptima(c.db, c.sweep_id);

  if (!by.empty()) {
    // The best cell per value of the --by columns.
    std::map<std::vector<std::string>, analysis::CellOptimum> best;
    for (const auto& o : optima) {
      std::vector<std::string> group;
      for (const auto& col : by) group.push_back(analysis::CellText(o, col));
      auto it = best.find(group);
      if (it == best.end() || o.ehat_min < it->second.ehat_min) best[group] = o;
    }
    optima.clear();
    for (auto& [group, o] : best) optima.push_back(o);
  }
  const std::vector<std::string> cell_columns = analysis::RobotColumns();
  std::vector<std::string> columns = cell_columns;
  for (const char* c2 : {"theta0_opt_deg", "ehat_min", "error_bound_deg", "on_edge",
                         "active_constraint", "search", "points", "theta0_stable_from_deg",
                         "theta0_opt_stable_deg", "ehat_opt_stable", "stable_premium_pct"}) {
    columns.emplace_back(c2);
  }
  RowPrinter printer(format, columns, out);
  for (const auto& o : optima) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (const auto& col : cell_columns) {
      const std::string text = analysis::CellText(o, col);
      if (text.empty()) row.push_back(nullptr);
      else if (const std::optional<double> v = analysis::ShownNumber(o, col)) row.push_back(*v);
      else row.push_back(text);
    }
    row.push_back(o.theta0_opt_deg);
    row.push_back(o.ehat_min);
    row.push_back(o.error_bound_deg);
    row.push_back(o.on_edge ? "yes" : "no");
    row.push_back(analysis::ActiveConstraint(o));
    row.push_back(o.adaptive ? "adaptive" : "grid+parabola");
    row.push_back(o.points);
    for (const std::optional<double>& v : {o.theta0_stable_from_deg, o.theta0_opt_stable_deg, o.ehat_opt_stable,
                                           o.stable_premium_pct}) {
      row.push_back(v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr));
    }
    printer.Row(row);
  }
  printer.Finish();
  return 0;
}

Registered AddStoredOptimum(CLI::App& sub) { return AddOptimumWith(sub, &RunStoredOptima); }

}  // namespace hopsweep::client
