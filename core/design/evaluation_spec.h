#pragma once

#include <string>
#include <vector>

#include "core/design/design_spec.h"

// One design's evaluation as an ordinary adaptive sweep spec: the design spec without its
// [design] table, with the design's values written in. Deterministic: the same base and the
// same values give the same text, byte for byte, whatever the design's bounds, objective or
// search, so a stored evaluation is found again by its text (and reused) by any later design
// over the same robot.

namespace hopsweep::design {

std::string EvaluationSpecText(const DesignSpec& spec, const std::vector<double>& x);

}  // namespace hopsweep::design
