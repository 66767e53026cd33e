#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/model/apex_map.h"
#include "core/model/params.h"
#include "core/model/stance_integrator.h"

// Self-stability of a passive gait under a fixed touchdown angle (docs/model.md section 10).
//
// The apex map (apex_map.h) has a one-parameter family of fixed points (one passive gait per h
// at this theta0), so its 2x2 Jacobian J at a fixed point has the eigenvalue 1 along that
// family; for the SLIP, energy conservation makes (g, x_dot) the matching left eigenvector.
// The other eigenvalue, lambda = tr J - 1, decides: |lambda| < 1 self-stable.
//
// J comes from one extra half-stance integration at the solved gait with the 4x4
// state-transition matrix Phi (touchdown -> mid-stance; three columns integrated, the fourth
// from the flow direction). The gait's stance is symmetric under
// R = diag(1, -1, -1, 1) (time reversal), so the whole stance's matrix is R Phi^-1 R Phi: the
// perturbed stance is not symmetric, but its linearisation about the symmetric one is fixed by
// Phi. Then the liftoff event's shift and the flight close the chain (ChainApexJacobian).

namespace hopsweep::model {

// The stability integration's rtol: min(factor * rtol, cap), per integrator. Its
// sensitivities are outside error control, so lambda's error follows the state's tolerance and
// the steps the state allows. CVODE, measured over theta0 = 2..60 deg at h = 0.57 and 0.70 m
// (docs/validation.md §8): max error 3.2e-7 at 1e-9, with 23 % fewer steps than at the sample's
// default rtol. ARKODE, to the gait's mid-stance time: over 1,278 warm samples (SLIP and full;
// k 5, 10, 20 kN/m; h 0.57, 0.7, 1.0 m; theta0 5..40 deg) against rtol 1e-13, max error 3.8e-8
// at 1e-8 and 1.4e-7 at 3e-8 (tests/bench/accuracy_check.sh; docs/benchmarks.md).
struct StabilityTolerance {
  double factor;  // times the sample's rtol
  double cap;     // never looser than this
  // Integrate to the mid-stance time the gait solve found, with no event functions (ARKODE:
  // no root finding, and lambda as exact); else to the pass's own l_dot = 0 event (CVODE:
  // its Adams error at a fixed time is ~3x its error at its own root, 7.8e-7 against 2.1e-7 at
  // 1e-9, since a root sits where its own trajectory is symmetric).
  bool to_known_mid_stance;
};
inline constexpr StabilityTolerance kArkodeStabilityTolerance{100.0, 1e-8, true};
inline constexpr StabilityTolerance kCvodeStabilityTolerance{10.0, 1e-9, false};

double StabilityRtol(const SolverOptions& solver);

enum class StabilityStatus {
  kNotRequested,  // SolverOptions::stability is off (and any sample without a gait)
  kNotDefined,    // at_rest touchdown: the passive gait is not a fixed point of its map
  kOk,
  kFailed,  // the extra integration did not reach mid-stance, or Phi was singular
};

std::string_view Name(StabilityStatus status);

struct ApexStability {
  StabilityStatus status = StabilityStatus::kNotRequested;
  double eigenvalue = 0.0;  // lambda = tr J - 1 (kOk only)
  ApexJacobian jacobian;    // J (kOk only)
  long steps = 0;           // of the extra integration
  long rhs_evals = 0;
};

// True when |lambda| < 1 (and it was computed).
bool SelfStable(const ApexStability& stability);

// The stop time of a sample's stability pass (ComputeApexStability) for a gait whose mid-stance
// the gait solve found at mid_stance_s after touchdown: that time, or none (the pass's own event).
std::optional<double> StabilityStopTime(const SolverOptions& solver, double mid_stance_s);

// params must pass Validate(); (gait, apex_speed_m_per_s) is a solved passive gait. Its half
// stance is integrated again with the transition matrix, at `rtol` (samples use
// StabilityRtol(params.solver)), to mid_stance_s with no event functions when given (the time
// is known: root finding was a tenth of the pass), else to its own l_dot = 0 event.
ApexStability ComputeApexStability(const HopperParams& params, const GaitParams& gait,
                                   double apex_speed_m_per_s, std::optional<double> mid_stance_s,
                                   StanceIntegrator& integrator, double rtol);

// One solved gait of a line whose mid-stance time is known (StabilityStopTime gave one).
struct StabilityRequest {
  GaitParams gait;
  double apex_speed_m_per_s;
  double mid_stance_s;
};

// ComputeApexStability for several solved gaits of one robot (params), to their known
// mid-stance times, kEnsembleMembers at a time as one ODE system
// (StanceIntegrator::IntegrateEnsembleFor): each member meets its own tolerance (the error test
// takes the largest member's norm), and the steps' overhead is shared. A result differs from
// ComputeApexStability's in its last bits (the shared steps are at most as long as its own);
// for one set of gaits it is deterministic.
std::vector<ApexStability> ComputeApexStabilities(const HopperParams& params,
                                                  std::span<const StabilityRequest> gaits,
                                                  StanceIntegrator& integrator, double rtol);

}  // namespace hopsweep::model
