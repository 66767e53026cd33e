#pragma once

#include <vector>

#include "client/design/evaluation.h"

// Evaluates designs in this process: every (design, cell) pair is one optimum search by the
// science core (model::FindOptimum, the adaptive sweep's worker's search), spread over threads,
// each with its own Workspace. Deterministic: a pair's result does not depend on the thread.

namespace hopsweep::design {

std::vector<Evaluation> EvaluateHere(const DesignSpec& spec, const std::vector<std::vector<double>>& designs,
                                     int threads);

}  // namespace hopsweep::design
