#pragma once

#include <cstdint>
#include <string>

#include "worker/model/params.h"

// The content key of one grid point: a hash of everything that determines its result (model
// version, model and touchdown kinds, every parameter, tolerances, integrator, gait method).
// Two sweeps that contain the same point share its key, so the stored result is reused and a
// re-issued job's late result is recognised as a duplicate.

namespace hopsweep::spec {

// The canonical encoding that is hashed: "v<model version>;<model>;[<touchdown>;]<integrator>;
// <method>;" then the IEEE-754 bytes (little-endian, as on every supported machine) of m, k, L, b,
// g, h, theta0, k_m, g_e, r, rtol, gait_tol, then I_b, I_l for the full model, then 'V' and
// V_max when the motor is limited. Exact: two points share it only if every input is equal.
std::string CanonicalPoint(const model::HopperParams& params, const model::GaitParams& gait);

// 16 lowercase hex digits of the 64-bit FNV-1a hash of CanonicalPoint().
std::string PointKey(const model::HopperParams& params, const model::GaitParams& gait);

}  // namespace hopsweep::spec
