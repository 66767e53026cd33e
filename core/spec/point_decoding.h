#pragma once

#include <cstddef>

#include "core/model/params.h"
#include "core/spec/sweep_spec.h"

// Inside hopsweep_spec: one axis's i-th value set into a point's parameters, what decoding a
// grid index (PointAt) and the spec's checks (spec_validation.cc) both do.

namespace hopsweep::spec {

void ApplyAxisValue(const Axis& axis, std::size_t i, model::HopperParams& params, model::GaitParams& gait);

}  // namespace hopsweep::spec
