#include "client/design/fleet_evaluator.h"

#include <chrono>
#include <stdexcept>
#include <thread>

#include "client/design/stored_evaluation.h"
#include "core/design/evaluation_spec.h"
#include "core/protocol/states.h"
#include "core/store/results_store.h"

namespace hopsweep::design {

// Polled this often: a sweep's end is in the database the moment it is (SetState commits), and
// one cell's search takes milliseconds, so a slower poll would be most of a batch's time.
constexpr auto kPoll = std::chrono::milliseconds(10);

FleetEvaluator::FleetEvaluator(const DesignSpec& spec, std::string db_path, FleetHooks hooks)
    : spec_(spec), db_path_(std::move(db_path)), hooks_(std::move(hooks)) {}

std::vector<Evaluation> FleetEvaluator::operator()(const std::vector<std::vector<double>>& designs) {
  store::ResultsStore store(db_path_, store::ResultsStore::Access::kRead);
  std::vector<std::string> ids;
  for (const std::vector<double>& x : designs) {
    const std::string text = EvaluationSpecText(spec_, x);
    const std::optional<store::SweepRow> stored = store.SweepWithSpec(text);
    if (stored && stored->state == protocol::SweepState::kDone) {
      ++counts_.reused;
      ids.push_back(stored->id);
    } else if (stored) {
      ++counts_.resumed;
      ids.push_back(stored->id);
    } else {
      ++counts_.submitted;
      ids.push_back(hooks_.submit(text));
    }
  }
  for (const std::string& id : ids) {
    for (;;) {
      const std::optional<store::SweepRow> row = store.Sweep(id);
      if (row && row->state == protocol::SweepState::kDone) break;
      if (row && protocol::HasEnded(row->state)) {
        throw std::runtime_error("design: evaluation sweep " + id + " ended " + std::string(protocol::Name(row->state)) +
                                 (row->message.empty() ? "" : ": " + row->message) + "; the design cannot be judged");
      }
      if (hooks_.check) hooks_.check();
      std::this_thread::sleep_for(kPoll);
    }
  }
  std::vector<Evaluation> out;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    out.push_back(StoredEvaluation(spec_, store, ids[i], designs[i]));
    sweeps_.push_back(ids[i]);
  }
  return out;
}

}  // namespace hopsweep::design
