#include <cmath>

#include "core/model/stance_integrator.h"
#include "core/model/stance_trig.h"

namespace hopsweep::model::stance_callbacks {
namespace {

constexpr double kRidingAbsTol = 1e30;
constexpr double kRidingWeight = 1.0 / kRidingAbsTol;

}  // namespace

int Rhs(double /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* data = static_cast<const UserData*>(user_data);
  StanceDerivatives(data->constants, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), data->size);
  return 0;
}

int EnsembleRhs(double /*s*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* data = static_cast<const UserData*>(user_data);
  const double* in = N_VGetArrayPointer(y);
  double* out = N_VGetArrayPointer(ydot);
  for (std::size_t m = 0; m < data->members; ++m) {
    const std::size_t at = m * data->size;
    StanceDerivatives(data->constants, in + at, out + at, data->size);
    const double scale = data->time_scales[m];  // d/ds = t_end d/dt
    for (std::size_t i = at; i < at + data->size; ++i) out[i] *= scale;
  }
  return 0;
}

int Roots(double /*t*/, N_Vector y, double* g, void* user_data) {
  const auto* data = static_cast<const UserData*>(user_data);
  const double* s = N_VGetArrayPointer(y);
  const StanceConstants& c = data->constants;
  // l_ddot as ComputeAccelerations has it, to the bit, with the one cosine the fall guard needs
  // too (theta_ddot and its sine are not needed here: evaluated at every step).
  const double l = s[kLength];
  const double w = s[kAngleRate];
  const double cos_t = StanceCos(s[kAngle]);
  g[kRootMidStance] = s[kLengthRate];
  g[kRootPeakSpeed] =
      l * w * w - c.k_over_m_per_s2 * (l - c.leg_length_m) - c.gravity_m_per_s2 * cos_t;
  g[kRootFall] = cos_t;
  g[kRootCollapse] = s[kLength] - kCollapseFraction * c.leg_length_m;
  g[kRootLiftoff] = s[kLength] - c.leg_length_m;
  return 0;
}

int ErrorWeights(N_Vector y, N_Vector ewt, void* user_data) {
  const auto* data = static_cast<const UserData*>(user_data);
  const double* s = N_VGetArrayPointer(y);
  double* weight = N_VGetArrayPointer(ewt);
  for (std::size_t i = 0; i < kStanceStateSize; ++i) {
    const double scale = data->rtol * std::fabs(s[i]) + data->abstol[i];
    if (!(scale > 0.0)) return -1;
    weight[i] = 1.0 / scale;
  }
  // The variations ride (SetAbsoluteTolerances): their weight is 1 / kRidingAbsTol, a constant,
  // and rtol |s_i| vanishes beside kRidingAbsTol, so the division is skipped.
  for (std::size_t i = kStanceStateSize; i < data->size; ++i) weight[i] = kRidingWeight;
  return 0;
}

int EnsembleErrorWeights(N_Vector y, N_Vector ewt, void* user_data) {
  const auto* data = static_cast<const UserData*>(user_data);
  const double* s = N_VGetArrayPointer(y);
  double* weight = N_VGetArrayPointer(ewt);
  for (std::size_t m = 0; m < data->members; ++m) {
    const std::size_t at = m * data->size;
    for (std::size_t i = 0; i < kStanceStateSize; ++i) {
      const double scale = data->rtol * std::fabs(s[at + i]) + data->abstol[i];
      if (!(scale > 0.0)) return -1;
      weight[at + i] = 1.0 / scale;
    }
    for (std::size_t i = kStanceStateSize; i < data->size; ++i) weight[at + i] = kRidingWeight;
  }
  return 0;
}

void SetAbsoluteTolerances(const StanceConstants& c, double rtol, std::size_t size,
                           N_Vector atol) {
  double* a = N_VGetArrayPointer(atol);
  const double length = c.leg_length_m;
  const double speed = std::sqrt(c.gravity_m_per_s2 * length);
  a[kLength] = rtol * length;
  a[kAngle] = rtol;  // 1 rad
  a[kLengthRate] = rtol * speed;
  a[kAngleRate] = rtol * speed / length;
  a[kWork] = rtol * speed * length;  // (m/s)^2 * s scale: speed^2 * sqrt(L/g)
  // Sensitivities ride on the steps chosen for the state and are kept out of error control
  // (a huge absolute tolerance zeroes their error weight): they steer Newton and move the
  // outputs through the last, tiny Newton step; the residual itself is error-controlled.
  for (std::size_t i = kStanceStateSize; i < size; ++i) a[i] = kRidingAbsTol;
}

double StopTime(const StanceConstants& c) {
  // A linear-spring stance lasts pi sqrt(m/k); a fall from the vertical takes a few sqrt(L/g).
  // Anything longer than this has no mid-stance and is reported as timed out.
  return 20.0 * 3.14159265358979323846 / std::sqrt(c.k_over_m_per_s2) +
         20.0 * std::sqrt(c.leg_length_m / c.gravity_m_per_s2);
}

void LoadStart(const StanceConstants& c, const StanceStart& start, std::size_t size, N_Vector y) {
  LoadStart(c, start, size, N_VGetArrayPointer(y));
}

void LoadStart(const StanceConstants& c, const StanceStart& start, std::size_t size, double* s) {
  s[kLength] = c.leg_length_m;
  s[kAngle] = start.angle_rad;
  s[kLengthRate] = start.length_rate_m_per_s;
  s[kAngleRate] = start.angle_rate_rad_per_s;
  s[kWork] = 0.0;
  if (size == kStanceStateWithTangentSize) {
    for (std::size_t column = kAngle; column <= kAngleRate; ++column) {
      for (std::size_t row = kLength; row <= kAngleRate; ++row) {
        s[TangentIndex(row, column)] = row == column ? 1.0 : 0.0;
      }
    }
    return;
  }
  if (size < kStanceStateWithSensitivitySize) return;
  s[kSensLength] = 0.0;
  s[kSensAngle] = 0.0;
  s[kSensLengthRate] = start.length_rate_sensitivity;
  s[kSensAngleRate] = start.angle_rate_sensitivity;
  s[kSensWork] = 0.0;
}

std::size_t StateSize(StanceVariations variations) {
  switch (variations) {
    case StanceVariations::kNone: return kStanceStateSize;
    case StanceVariations::kApexSpeed: return kStanceStateWithSensitivitySize;
    case StanceVariations::kTangent: return kStanceStateWithTangentSize;
  }
  return kStanceStateSize;
}

void SilenceErrors(int, const char*, const char*, char*, void*) {}

}  // namespace hopsweep::model::stance_callbacks
