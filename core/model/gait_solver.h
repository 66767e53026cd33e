#pragma once

#include <optional>
#include <string>

#include "core/model/params.h"
#include "core/model/stance_integrator.h"

// The passive-gait solver: for (h, theta0) find the apex speed x_dot0 whose stance is
// time-reversal symmetric, i.e. theta = 0 at the instant l_dot = 0. One evaluation integrates
// half a stance; the other half follows by symmetry.
//
// Convergence: the search stops when |theta(t_mid)| <= gait_tol_rad (for a final Newton step
// applied along the sensitivities, when the quadratic model predicts so; the residual reported
// is then that prediction). After the search the best residual is verified against
// max(gait_tol_rad, kResidualFloorFactor * rtol): a larger one means the search closed on a
// discontinuity (a stance that falls), not a gait; one in between is accepted as a gait
// whose root is limited by the integrator's noise.

namespace hopsweep::model {

// The integrator cannot place theta(t_mid) better than a small multiple of rtol (1 rad scale);
// a residual above 1000 rtol is far outside that noise and marks a jump, not a root.
inline constexpr double kResidualFloorFactor = 1000.0;

enum class GaitStatus { kOk, kNoPeriodicGait, kFalls, kIntegratorFailed };

// Where a solve starts: an apex speed and, when a nearby solve measured it, the curvature of the
// residual theta(t_mid)(x_dot0) there. With the curvature known before the first integration,
// the linearised last step (see below) can end a warm solve after that one integration.
struct GaitGuess {
  GaitGuess(double speed_m_per_s, double curvature = 0.0)  // implicit: a bare speed is a guess
      : apex_speed_m_per_s(speed_m_per_s), curvature_rad_s2_per_m2(curvature) {}
  double apex_speed_m_per_s;
  double curvature_rad_s2_per_m2;  // |d^2 theta(t_mid) / d x_dot0^2| nearby; 0 = unknown
};

// A curvature carried from a neighbour is trusted only this many times over: along a theta0
// line it changes by a few per cent per 0.5 deg (docs/benchmarks.md), so a factor 4 covers
// every step a warm start uses it across, and the predicted residual stays a bound.
inline constexpr double kCarriedCurvatureSafety = 4.0;

struct GaitSolution {
  GaitStatus status = GaitStatus::kIntegratorFailed;
  std::string message;
  double apex_speed_m_per_s = 0.0;  // x_dot0
  double residual_rad = 0.0;        // theta(t_mid) at the solution
  StanceStart start{};
  StanceTrace half_stance;          // touchdown -> mid-stance at the solution
  int iterations = 0;               // root-finder iterations
  int integrations = 0;             // half-stance integrations
  long steps = 0;                   // integrator steps, summed
  long rhs_evals = 0;               // right-hand-side evaluations, summed
  bool used_fallback = false;       // Newton gave up and the bracketing search finished
  // |d^2 theta(t_mid) / d x_dot0^2| from Newton's last two derivatives (rad s^2/m^2); 0 when
  // the solve did not measure it (one integration, or bracketing).
  double measured_curvature = 0.0;
};

// guess: a warm start (e.g. from the neighbouring theta0's solutions, warm_start.h); the
// linear-theory speed otherwise. Never throws for physics outcomes; they are statuses.
GaitSolution SolvePassiveGait(const HopperParams& params, const GaitParams& gait,
                              StanceIntegrator& integrator,
                              std::optional<GaitGuess> guess = std::nullopt);

std::string_view Name(GaitStatus status);

}  // namespace hopsweep::model
