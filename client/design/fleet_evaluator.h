#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "client/design/evaluation.h"

// Evaluates a batch of designs on the fleet: each design not stored yet becomes one adaptive
// sweep (EvaluationSpecText) handed to a coordinator, all of a batch at once so the workers
// search its cells in parallel; a design whose sweep is stored already (done, found by its exact
// text) is read back, one still running (a coordinator restarted mid-batch resumes it) is waited
// for. Nothing evaluated once is computed again, in this run or any later one on the same store.

namespace hopsweep::design {

struct FleetHooks {
  // Hands a spec text to the coordinator; returns the sweep's id. Throws on a refusal.
  std::function<std::string(const std::string& spec_text)> submit;
  // Called while waiting (every poll); throws to give up (e.g. every worker exited).
  std::function<void()> check;
};

struct FleetCounts {
  std::uint64_t submitted = 0;  // sweeps this run submitted
  std::uint64_t reused = 0;     // designs read back from sweeps stored before
  std::uint64_t resumed = 0;    // designs whose sweep was running when asked for
};

class FleetEvaluator {
 public:
  FleetEvaluator(const DesignSpec& spec, std::string db_path, FleetHooks hooks);
  std::vector<Evaluation> operator()(const std::vector<std::vector<double>>& designs);
  const FleetCounts& counts() const { return counts_; }
  // The sweep ids of every evaluation, in the order evaluated.
  const std::vector<std::string>& sweeps() const { return sweeps_; }

 private:
  const DesignSpec& spec_;
  std::string db_path_;
  FleetHooks hooks_;
  FleetCounts counts_;
  std::vector<std::string> sweeps_;
};

}  // namespace hopsweep::design
