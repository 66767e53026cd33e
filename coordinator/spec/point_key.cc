#include "coordinator/spec/point_key.h"

#include <cstdio>
#include <cstring>

namespace hopsweep::spec {
namespace {

// Numbers enter the canonical encoding as their 8 IEEE-754 bytes: exact, and an order of
// magnitude cheaper than any text form (every stored result needs its key).
void Append(std::string& out, double value) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  out.append(bytes, sizeof value);
}

}  // namespace

std::string CanonicalPoint(const model::HopperParams& p, const model::GaitParams& gait) {
  std::string out;
  out.reserve(192);
  out += "v" + std::to_string(HOPSWEEP_MODEL_VERSION) + ";";
  out += model::Name(p.model.kind);
  out += ';';
  const bool full = p.model.kind == model::ModelKind::kFull;
  if (full) {
    out += model::Name(p.model.touchdown);
    out += ';';
  }
  out += model::Name(p.solver.integrator);
  out += ';';
  out += model::Name(p.solver.method);
  out += ';';
  const model::RobotParams& r = p.robot;
  for (double v : {r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, r.damping_N_s_per_m,
                   r.gravity_m_per_s2, gait.apex_height_m, gait.touchdown_angle_rad,
                   p.motor.torque_constant_Nm_per_A, p.motor.transmission_rad_per_m,
                   p.motor.resistance_ohm, p.solver.rtol, p.solver.gait_tol_rad}) {
    Append(out, v);
  }
  if (full) {
    Append(out, r.body_inertia_kg_m2);
    Append(out, r.leg_inertia_kg_m2);
  }
  if (p.motor.max_voltage_V) {
    out += 'V';
    Append(out, *p.motor.max_voltage_V);
  }
  return out;
}

std::string PointKey(const model::HopperParams& params, const model::GaitParams& gait) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (unsigned char c : CanonicalPoint(params, gait)) {
    hash ^= c;
    hash *= 1099511628211ull;  // FNV prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace hopsweep::spec
