#pragma once

#include <functional>
#include <string>

#include "core/spec/sweep_spec.h"

// A parsed spec's checks (inside hopsweep_spec; ParseSpec calls them): the axes it must have,
// its size against the limits, every axis value through the model's own Validate(), and the
// grid's corner (h > L cos(theta0) everywhere). Sets spec.total_points.

namespace hopsweep::spec {

// Reports a bad value (line 0: none to name) and throws; never returns.
using FailFn = std::function<void(int line, const std::string& key, const std::string& why)>;
// The spec line that sets a key ("robot.h"), 0 when none does.
using LineFn = std::function<int(const std::string& key)>;

void ValidateAndCount(SweepSpec& spec, const SpecLimits& limits, const FailFn& fail, const LineFn& line_of);

}  // namespace hopsweep::spec
