#include "client/design/stored_evaluation.h"

#include <map>

#include "core/design/evaluation_spec.h"
#include "core/protocol/states.h"

namespace hopsweep::design {

Evaluation StoredEvaluation(const DesignSpec& spec, store::ResultsStore& store, const std::string& sweep_id,
                            const std::vector<double>& x) {
  const std::map<std::uint64_t, store::SearchRow> searches = store.Searches(sweep_id);
  std::map<std::uint64_t, std::vector<SearchSample>> taken;
  std::map<std::uint64_t, std::optional<SearchSample>> optimum;
  store.ForEachSample(sweep_id, [&](const store::StoredCell&, const store::StoredSample& s) {
    SearchSample sample{s.theta0_deg, s.status, s.values};
    if (s.role == protocol::SampleRole::kOptimum) optimum[s.idx] = std::move(sample);
    else taken[s.idx].push_back(std::move(sample));
  }, std::nullopt, /*evaluations=*/true);
  std::vector<CellOutcome> cells;
  for (std::uint64_t cell = 0; cell < spec.base.total_points; ++cell) {
    std::vector<SearchSample>& samples = taken[cell];
    if (optimum[cell]) samples.push_back(std::move(*optimum[cell]));  // the search took it last
    SearchSummary summary;
    if (auto it = searches.find(cell); it != searches.end()) {
      summary = {it->second.outcome.status, it->second.outcome.motor_constraint_active, it->second.outcome.on_scan_edge};
    }
    cells.push_back(OutcomeOf(spec, DesignPoint(spec, cell, x).params, summary, samples));
  }
  return Judge(spec, x, std::move(cells));
}

std::optional<std::string> StoredEvaluationSweep(const DesignSpec& spec, store::ResultsStore& store,
                                                 const std::vector<double>& x) {
  const std::optional<store::SweepRow> row = store.SweepWithSpec(EvaluationSpecText(spec, x));
  if (!row || row->state != protocol::SweepState::kDone) return std::nullopt;
  return row->id;
}

}  // namespace hopsweep::design
