#pragma once

#include <optional>
#include <string>
#include <vector>

#include "client/design/evaluation.h"
#include "core/store/results_store.h"

// A design's evaluation read back from its stored adaptive sweep: every sample each cell's
// search took (the cell's optimum last, as the search took it) and the search's outcome, judged
// by the same OutcomeOf and Judge as an evaluation in this process.

namespace hopsweep::design {

Evaluation StoredEvaluation(const DesignSpec& spec, store::ResultsStore& store, const std::string& sweep_id,
                            const std::vector<double>& x);

// The done sweep that evaluated `x`, if the store has one (found by its exact spec text).
std::optional<std::string> StoredEvaluationSweep(const DesignSpec& spec, store::ResultsStore& store,
                                                 const std::vector<double>& x);

}  // namespace hopsweep::design
