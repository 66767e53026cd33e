#include "client/plot/sweep_data.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <set>

#include "client/plot/plot_error.h"
#include "core/model/sample_fields.h"
#include "core/store/where_filter.h"

namespace hopsweep::plot {

std::map<std::int64_t, std::vector<SamplePoint>> ReadSamples(store::ResultsStore& store, const std::string& sweep_id,
                                                             const std::optional<std::vector<std::int64_t>>& cells) {
  const std::size_t ehat = model::SampleFieldIndex("ehat"), feasible = model::SampleFieldIndex("feasible_stance"),
                    v_peak = model::SampleFieldIndex("v_peak"), eigenvalue = model::SampleFieldIndex("apex_eigenvalue");
  std::map<std::int64_t, std::vector<SamplePoint>> samples;
  store.ForEachSample(sweep_id, [&](const store::StoredCell& cell, const store::StoredSample& s) {
    // A NULL feasibility (no gait) is not 0: only a stored 0 or a saturated motor is infeasible.
    samples[cell.id].push_back({s.theta0_deg, s.values[ehat], s.values[v_peak], model::HasGait(s.status),
                                s.status != model::SampleStatus::kMotorSaturates && s.values[feasible] != 0.0,
                                model::HasGait(s.status) ? s.values[eigenvalue] : std::numeric_limits<double>::quiet_NaN()});
  }, cells);
  for (auto& [id, points] : samples) {
    std::sort(points.begin(), points.end(),
              [](const SamplePoint& a, const SamplePoint& b) { return a.theta_deg < b.theta_deg; });
  }
  return samples;
}

SweepData Join(const std::vector<analysis::CellOptimum>& optima,
               std::map<std::int64_t, std::vector<SamplePoint>> samples) {
  SweepData data;
  data.samples = std::move(samples);
  for (const analysis::CellOptimum& o : optima) {
    if (data.samples.count(o.cell_id)) data.optima.push_back(o);
  }
  return data;
}

SweepData LoadSweepData(store::ResultsStore& store, const std::string& sweep_id, const std::string& where) {
  const store::SqlFilter filter = store::CompileFilter(where, store::ResultsStore::QueryColumns());
  // The optima come from every sample of a cell; --where only chooses which cells are shown.
  // The filter picks cells: a cell with any matching point is drawn whole (a figure's curve is
  // a cell's theta0 line).
  std::optional<std::vector<std::int64_t>> cells;
  if (!filter.sql.empty()) cells = store.CellsMatching(sweep_id, filter);
  SweepData data = Join(analysis::CellOptima(store, sweep_id), ReadSamples(store, sweep_id, cells));
  if (data.optima.empty()) {
    throw PlotError("sweep " + sweep_id + " has no cell with a gait" +
                    (where.empty() ? "" : " matching --where \"" + where + "\""));
  }
  return data;
}

SweepData SelectCells(const SweepData& data, const std::function<bool(const analysis::CellOptimum&)>& keep) {
  SweepData out;
  for (const analysis::CellOptimum& o : data.optima) {
    if (!keep(o)) continue;
    out.optima.push_back(o);
    out.samples[o.cell_id] = SamplesOf(data, o);
  }
  return out;
}

const std::vector<SamplePoint>& SamplesOf(const SweepData& data, const analysis::CellOptimum& o) {
  return data.samples.at(o.cell_id);
}

double AxisValue(const analysis::CellOptimum& o, const std::string& axis) {
  return analysis::CellNumber(o, axis).value_or(std::numeric_limits<double>::quiet_NaN());
}

std::vector<std::string> VaryingColumns(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<std::string> out;
  for (const model::ParamField* field : analysis::CellFields()) {
    std::set<std::string> values;
    for (const auto& o : optima) values.insert(analysis::CellText(o, *field));
    if (values.size() > 1) out.emplace_back(field->name);
  }
  return out;
}

}  // namespace hopsweep::plot
