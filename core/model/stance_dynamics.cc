#include "core/model/stance_dynamics.h"

#include <cmath>

#include "core/model/stance_trig.h"

namespace hopsweep::model {

StanceConstants MakeStanceConstants(const HopperParams& params) {
  const RobotParams& r = params.robot;
  const bool full = params.model.kind == ModelKind::kFull;
  return StanceConstants{
      .gravity_m_per_s2 = r.gravity_m_per_s2,
      .k_over_m_per_s2 = r.stiffness_N_per_m / r.mass_kg,
      .leg_length_m = r.leg_length_m,
      .inertia_ratio_m2 = full ? r.leg_inertia_kg_m2 / r.mass_kg : 0.0,
  };
}

StanceAccelerations ComputeAccelerations(const StanceConstants& c, double l, double theta,
                                         double l_dot, double theta_dot) {
  const SinCos trig = StanceSinCos(theta);
  const double l_ddot = l * theta_dot * theta_dot - c.k_over_m_per_s2 * (l - c.leg_length_m) -
                        c.gravity_m_per_s2 * trig.cos;
  const double theta_ddot =
      (c.gravity_m_per_s2 * l * trig.sin - 2.0 * l * l_dot * theta_dot) /
      (l * l + c.inertia_ratio_m2);
  return {l_ddot, theta_ddot};
}

namespace {

// The Jacobian of (l_dot, theta_dot)' = (l_ddot, theta_ddot) with respect to (l, theta, l_dot,
// theta_dot): the coefficients of the variational equations S' = J S.
struct VariationalCoefficients {
  double dv_dl, dv_dt, dv_dw;
  double dw_dl, dw_dt, dw_dv, dw_dw;
};

// s and ds hold one column (dl, dtheta, dl_dot, dtheta_dot) of S and of S'.
void ApplyVariational(const VariationalCoefficients& j, const double* s, double* ds) {
  const double sl = s[0];
  const double st = s[1];
  const double sv = s[2];
  const double sw = s[3];
  ds[0] = sv;
  ds[1] = sw;
  ds[2] = j.dv_dl * sl + j.dv_dt * st + j.dv_dw * sw;
  ds[3] = j.dw_dl * sl + j.dw_dt * st + j.dw_dv * sv + j.dw_dw * sw;
}

}  // namespace

void StanceDerivatives(const StanceConstants& c, const double* y, double* dydt,
                       std::size_t size) {
  const double l = y[kLength];
  const double theta = y[kAngle];
  const double v = y[kLengthRate];
  const double w = y[kAngleRate];
  const SinCos trig = StanceSinCos(theta);
  const double sin_t = trig.sin;
  const double cos_t = trig.cos;
  const double g = c.gravity_m_per_s2;
  // One division: the variational coefficients below share it.
  const double inv_denom = 1.0 / (l * l + c.inertia_ratio_m2);
  const double numer = g * l * sin_t - 2.0 * l * v * w;
  const double w_dot = numer * inv_denom;

  dydt[kLength] = v;
  dydt[kAngle] = w;
  dydt[kLengthRate] = l * w * w - c.k_over_m_per_s2 * (l - c.leg_length_m) - g * cos_t;
  dydt[kAngleRate] = w_dot;
  dydt[kWork] = v * v;
  if (size < kStanceStateWithSensitivitySize) return;

  // Variational equations S' = J S, with J the Jacobian of (l, theta, v, w)' above.
  const VariationalCoefficients j{
      .dv_dl = w * w - c.k_over_m_per_s2,
      .dv_dt = g * sin_t,
      .dv_dw = 2.0 * l * w,
      .dw_dl = (g * sin_t - 2.0 * v * w - 2.0 * l * w_dot) * inv_denom,
      .dw_dt = g * l * cos_t * inv_denom,
      .dw_dv = -2.0 * l * w * inv_denom,
      .dw_dw = -2.0 * l * v * inv_denom,
  };
  if (size == kStanceStateWithTangentSize) {
    for (std::size_t column = kAngle; column <= kAngleRate; ++column) {
      const std::size_t first = TangentIndex(kLength, column);
      ApplyVariational(j, y + first, dydt + first);
    }
    return;
  }
  ApplyVariational(j, y + kSensLength, dydt + kSensLength);
  dydt[kSensWork] = 2.0 * v * y[kSensLengthRate];
}

double EnergyPerMass(const StanceConstants& c, const double* y) {
  const double l = y[kLength];
  const double v = y[kLengthRate];
  const double w = y[kAngleRate];
  const double stretch = l - c.leg_length_m;
  return 0.5 * (v * v + (l * l + c.inertia_ratio_m2) * w * w) +
         c.gravity_m_per_s2 * l * std::cos(y[kAngle]) + 0.5 * c.k_over_m_per_s2 * stretch * stretch;
}

CartesianVelocity ToCartesian(double l, double theta, double l_dot, double theta_dot) {
  const double s = std::sin(theta);
  const double co = std::cos(theta);
  return {l_dot * s + l * theta_dot * co, l_dot * co - l * theta_dot * s};
}

PolarRates ToPolar(double l, double theta, double x_dot, double y_dot) {
  const double s = std::sin(theta);
  const double co = std::cos(theta);
  return {x_dot * s + y_dot * co, (x_dot * co - y_dot * s) / l};
}

}  // namespace hopsweep::model
