#pragma once

#include <span>
#include <string>
#include <vector>

#include "client/analysis/least_squares.h"
#include "core/model/user_error.h"

// Correction-factor fits of numeric optima against the paper's analytic form, each a least-
// squares problem solved by a LeastSquaresSolver (SuiteSparseQR in production):
//   global:   theta_num ~ c * theta_an, minimising the relative error (the paper's 1.2)
//   powerlaw: log theta_num = log C + alpha log m + beta log k + gamma log h_d + delta log L
//             (+ epsilon log k_m + zeta log g_e + eta log r when motors vary)
// Standard errors come from sigma^2 (A^T A)^-1 with sigma^2 the residual variance.

namespace hopsweep::analysis {

// The cells cannot determine the fit (too few, or a rank-deficient design): the user chooses
// another model or sweeps more cells.
class FitError : public UserError {
 public:
  using UserError::UserError;
};

struct FitPoint {
  double theta_num_rad;  // numeric optimum
  double theta_an_rad;   // prefactor-free (m g h_d / (k L^2))^(1/4)
  double m_kg, k_N_per_m, h_d_m, L_m;
  // The motor (torque constant N m/A, transmission rad/m, resistance ohm): power-law terms when
  // they vary in the data; 1 (log 0) when not given, so a constant motor drops out.
  double km_Nm_per_A = 1.0, ge_rad_per_m = 1.0, r_ohm = 1.0;
};

struct Fit {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<double> stderrs;
  std::vector<std::string> dropped;  // terms left out because their axis is constant, with why
  long observations = 0;
  double rms_relative_residual = 0;  // of theta_num
  double max_abs_relative_residual = 0;
};

Fit FitGlobalFactor(std::span<const FitPoint> points, LeastSquaresSolver& solver);
Fit FitPowerLaw(std::span<const FitPoint> points, LeastSquaresSolver& solver);

// theta predicted by a fit at a point (for `predict`).
double Predict(const Fit& fit, const FitPoint& point);

}  // namespace hopsweep::analysis
