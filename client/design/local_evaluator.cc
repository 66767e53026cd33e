#include "client/design/local_evaluator.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "core/model/validation_error.h"
#include "core/model/workspace.h"

namespace hopsweep::design {
namespace {

CellOutcome SearchCell(const DesignSpec& spec, const spec::Point& point, model::Workspace& workspace) {
  try {
    model::Validate(point.params);
    model::ValidateApexHeight(point.params, point.gait.apex_height_m);
  } catch (const model::ValidationError& e) {
    // Bounds were checked at their ends; a value between them that the model refuses (it never
    // should: its ranges are intervals) is an infeasible design, not a crash.
    CellOutcome c;
    c.reason = e.what();
    return c;
  }
  std::vector<SearchSample> samples;
  model::OptimumOptions options = SearchOptions(spec);
  options.on_sample = [&](double theta0_rad, const model::Sample& s) { samples.push_back(ToSearchSample(theta0_rad, s)); };
  const model::OptimumResult r = model::FindOptimum(point.params, point.gait.apex_height_m, workspace, options);
  return OutcomeOf(spec, point.params, {r.status, r.motor_constraint_active, r.minimum_on_scan_edge}, samples);
}

}  // namespace

std::vector<Evaluation> EvaluateHere(const DesignSpec& spec, const std::vector<std::vector<double>>& designs,
                                     int threads) {
  const std::size_t cells = spec.base.total_points;
  std::vector<CellOutcome> outcomes(designs.size() * cells);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    model::Workspace workspace;
    for (std::size_t i = next++; i < outcomes.size(); i = next++) {
      outcomes[i] = SearchCell(spec, DesignPoint(spec, i % cells, designs[i / cells]), workspace);
    }
  };
  const int n = std::clamp<int>(threads, 1, static_cast<int>(std::max<std::size_t>(outcomes.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::vector<Evaluation> out;
  for (std::size_t d = 0; d < designs.size(); ++d) {
    std::vector<CellOutcome> mine(outcomes.begin() + d * cells, outcomes.begin() + (d + 1) * cells);
    out.push_back(Judge(spec, designs[d], std::move(mine)));
  }
  return out;
}

}  // namespace hopsweep::design
