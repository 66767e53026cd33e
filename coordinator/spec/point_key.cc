#include "coordinator/spec/point_key.h"

#include <cstdio>

namespace hopsweep::spec {
namespace {

void Append(std::string& out, const char* name, double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%s=%.17g;", name, value);
  out += buffer;
}

}  // namespace

std::string CanonicalPoint(const model::HopperParams& p, const model::GaitParams& gait) {
  std::string out = "v" + std::to_string(HOPSWEEP_MODEL_VERSION) + ";";
  out += std::string(model::Name(p.model.kind)) + ";";
  if (p.model.kind == model::ModelKind::kFull) out += std::string(model::Name(p.model.touchdown)) + ";";
  const model::RobotParams& r = p.robot;
  Append(out, "m", r.mass_kg);
  Append(out, "k", r.stiffness_N_per_m);
  Append(out, "L", r.leg_length_m);
  if (p.model.kind == model::ModelKind::kFull) {
    Append(out, "Ib", r.body_inertia_kg_m2);
    Append(out, "Il", r.leg_inertia_kg_m2);
  }
  Append(out, "b", r.damping_N_s_per_m);
  Append(out, "g", r.gravity_m_per_s2);
  Append(out, "h", gait.apex_height_m);
  Append(out, "theta0", gait.touchdown_angle_rad);
  const model::MotorParams& m = p.motor;
  Append(out, "km", m.torque_constant_Nm_per_A);
  Append(out, "ge", m.transmission_rad_per_m);
  Append(out, "r", m.resistance_ohm);
  if (m.max_voltage_V) Append(out, "vmax", *m.max_voltage_V);
  Append(out, "rtol", p.solver.rtol);
  Append(out, "gait_tol", p.solver.gait_tol_rad);
  out += std::string(model::Name(p.solver.integrator)) + ";" +
         std::string(model::Name(p.solver.method));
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
