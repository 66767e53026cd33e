#include "client/plot/sweep_data.h"

#include <algorithm>
#include <limits>
#include <set>

#include "client/plot/plot_error.h"
#include "core/store/where_filter.h"
#include "core/model/sample_fields.h"

namespace hopsweep::plot {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A stored result as a number; NaN for NULL (a sample without a gait has no e_hat) or text.
double Number(const store::ResultsStore::Cell& cell) {
  return cell && std::holds_alternative<double>(*cell) ? std::get<double>(*cell) : kNaN;
}

}  // namespace

SweepData LoadSweepData(store::ResultsStore& store, const std::string& sweep_id, const std::string& where) {
  const store::SqlFilter filter = store::CompileFilter(where, store::ResultsStore::QueryColumns());
  const std::vector<std::size_t> cell_index = analysis::CellColumnIndices();
  const std::size_t theta = store::ResultsStore::ColumnIndex("theta0_deg"),
                    ehat = store::ResultsStore::ColumnIndex("ehat"),
                    status = store::ResultsStore::ColumnIndex("status"),
                    feasible = store::ResultsStore::ColumnIndex("feasible_stance"),
                    v_peak = store::ResultsStore::ColumnIndex("v_peak");
  SweepData data;
  store.Query(sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& row) {
    const std::string s = analysis::CellText(row[status]);
    const auto parsed = model::ParseSampleStatus(s);
    const bool gait = parsed && model::HasGait(*parsed);
    data.samples[analysis::CellKey(row, cell_index)].push_back(
        {Number(row[theta]), Number(row[ehat]), Number(row[v_peak]), gait,
         s != "motor_saturates" && Number(row[feasible]) != 0.0});
  });
  for (auto& [key, points] : data.samples) {
    std::sort(points.begin(), points.end(),
              [](const SamplePoint& a, const SamplePoint& b) { return a.theta_deg < b.theta_deg; });
  }
  // The optima come from every sample of a cell; --where only chooses which cells are shown.
  for (const analysis::CellOptimum& o : analysis::CellOptima(store, sweep_id)) {
    if (data.samples.count(analysis::CellKey(o))) data.optima.push_back(o);
  }
  if (data.optima.empty()) {
    throw PlotError("sweep " + sweep_id + " has no cell with a gait" +
                    (where.empty() ? "" : " matching --where \"" + where + "\""));
  }
  return data;
}

double AxisValue(const analysis::CellOptimum& o, const std::string& axis) {
  return analysis::CellNumber(o, axis, kNaN);
}

std::vector<std::string> VaryingColumns(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<std::string> out;
  for (const std::string& col : analysis::CellColumns()) {
    std::set<std::string> values;
    for (const auto& o : optima) values.insert(o.cell.at(col));
    if (values.size() > 1) out.push_back(col);
  }
  return out;
}

}  // namespace hopsweep::plot
