#pragma once

#include <cstddef>

#include "core/model/params.h"

// Stance dynamics of the SLIP (Eq. 13) and of the full model (docs/model.md), as pure
// functions over constant parameters and an explicit state. Foot pinned at the origin,
// CM = l (sin theta, cos theta), theta > 0 when the CM is ahead of the foot.
//
// Both models share one form: with mu = I_l / m (0 for the SLIP),
//   l_ddot     = l theta_dot^2 - (k/m)(l - L) - g cos(theta)
//   theta_ddot = (g l sin(theta) - 2 l l_dot theta_dot) / (l^2 + mu)
// The body pitch phi decouples (zero hip torque in stance), so I_b never enters the stance.

namespace hopsweep::model {

// Layout of the integrated state. kWork is the integral of l_dot^2 (m^2/s), which times
// b_tot is the stance energy bill; the last five entries are d(state)/d(x_dot0) and are only
// present when the gait solver asks for forward sensitivities.
enum StanceIndex : std::size_t {
  kLength = 0,     // l, m
  kAngle,          // theta, rad
  kLengthRate,     // l_dot, m/s
  kAngleRate,      // theta_dot, rad/s
  kWork,           // integral of l_dot^2 dt, m^2/s
  kSensLength,     // dl/dx_dot0, s
  kSensAngle,      // dtheta/dx_dot0, s/m
  kSensLengthRate, // dl_dot/dx_dot0, 1
  kSensAngleRate,  // dtheta_dot/dx_dot0, 1/m
  kSensWork,       // d(integral of l_dot^2)/dx_dot0, m
};
inline constexpr std::size_t kStanceStateSize = 5;
inline constexpr std::size_t kStanceStateWithSensitivitySize = 10;

// With the tangent (apex stability, apex_stability.h) the five states are followed by three
// columns of the state-transition matrix of x = (l, theta, l_dot, theta_dot): the responses to
// unit initial perturbations of theta, l_dot and theta_dot, y[TangentIndex(i, j)] =
// d x_i(t) / d x_j(0) for j = 1, 2, 3. The l column needs no integration: the flow maps the
// vector field onto itself, Phi f(x(0)) = f(x(t)) (apex_stability.cc). The work integral has
// no rows there.
inline constexpr std::size_t kTangentDimension = 4;  // rows: (l, theta, l_dot, theta_dot)
inline constexpr std::size_t kTangentColumns = 3;    // columns: theta, l_dot, theta_dot
inline constexpr std::size_t kStanceStateWithTangentSize =
    kStanceStateSize + kTangentDimension * kTangentColumns;
// The stability passes of several gaits of one line integrated as one system (an ensemble,
// apex_stability.h): this many members of kStanceStateWithTangentSize each, one after another.
inline constexpr std::size_t kEnsembleMembers = 8;
inline constexpr std::size_t kEnsembleSize = kEnsembleMembers * kStanceStateWithTangentSize;
// Row `row` (StanceIndex kLength..kAngleRate) of the column for the initial perturbation of
// state `column` (kAngle..kAngleRate).
constexpr std::size_t TangentIndex(std::size_t row, std::size_t column) {
  return kStanceStateSize + kTangentDimension * (column - 1) + row;
}

struct StanceConstants {
  double gravity_m_per_s2;
  double k_over_m_per_s2;     // k/m, 1/s^2: the SLIP depends on m, k only through this.
  double leg_length_m;        // L
  double inertia_ratio_m2;    // mu = I_l/m, m^2; 0 for the SLIP.
};

StanceConstants MakeStanceConstants(const HopperParams& params);

struct StanceAccelerations {
  double length_m_per_s2;      // l_ddot
  double angle_rad_per_s2;     // theta_ddot
};

StanceAccelerations ComputeAccelerations(const StanceConstants& c, double l, double theta,
                                         double l_dot, double theta_dot);

// dy/dt for y laid out as StanceIndex; size is kStanceStateSize,
// kStanceStateWithSensitivitySize or kStanceStateWithTangentSize.
void StanceDerivatives(const StanceConstants& c, const double* y, double* dydt, std::size_t size);

// Mechanical energy divided by m (J/kg): conserved along any stance of Eq. (13) / full model.
double EnergyPerMass(const StanceConstants& c, const double* y);

struct CartesianVelocity {
  double x_dot_m_per_s;
  double y_dot_m_per_s;
};

// CM velocity from the polar stance state: x_dot = l_dot sin + l theta_dot cos,
// y_dot = l_dot cos - l theta_dot sin (NOTES.md: the sign printed in Eq. 34 is wrong).
CartesianVelocity ToCartesian(double l, double theta, double l_dot, double theta_dot);

struct PolarRates {
  double l_dot_m_per_s;
  double theta_dot_rad_per_s;
};

// Inverse of ToCartesian at leg length l and angle theta.
PolarRates ToPolar(double l, double theta, double x_dot, double y_dot);

}  // namespace hopsweep::model
