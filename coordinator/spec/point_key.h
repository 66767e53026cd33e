#pragma once

#include <cstdint>
#include <string>

#include "worker/model/params.h"

// The content key of one grid point: a hash of everything that determines its result (model
// version, model and touchdown kinds, every parameter, tolerances, integrator, gait method).
// Two sweeps that contain the same point share its key, so the stored result is reused and a
// re-issued job's late result is recognised as a duplicate.

namespace hopsweep::spec {

// The canonical text that is hashed (also stored, so a key can be audited).
std::string CanonicalPoint(const model::HopperParams& params, const model::GaitParams& gait);

// 16 lowercase hex digits of the 64-bit FNV-1a hash of CanonicalPoint().
std::string PointKey(const model::HopperParams& params, const model::GaitParams& gait);

}  // namespace hopsweep::spec
