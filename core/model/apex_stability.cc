#include "core/model/apex_stability.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/model/enum_names.h"
#include "core/model/flight.h"

namespace hopsweep::model {
namespace {

constexpr std::size_t kN = kTangentDimension;
using Matrix = double[kN][kN];

// |theta| at the end of the stability pass above which it did not retrace the solved gait.
constexpr double kMidStanceAngleBound = 1e-4;

// The time reversal (l, theta, l_dot, theta_dot) -> (l, -theta, -l_dot, theta_dot).
constexpr double kReversal[kN] = {1.0, -1.0, -1.0, 1.0};

// Solves a x = b by Gaussian elimination with partial pivoting; false when a is singular.
// Phi is a flow's transition matrix (det Phi = (L^2 + mu) / (l_mid^2 + mu) > 0, Liouville), so
// a zero pivot only means a broken integration.
bool Solve(Matrix a, double* b) {
  for (std::size_t k = 0; k < kN; ++k) {
    std::size_t pivot = k;
    for (std::size_t i = k + 1; i < kN; ++i) {
      if (std::abs(a[i][k]) > std::abs(a[pivot][k])) pivot = i;
    }
    if (!(std::abs(a[pivot][k]) > 0.0)) return false;
    std::swap(a[k], a[pivot]);
    std::swap(b[k], b[pivot]);
    for (std::size_t i = k + 1; i < kN; ++i) {
      const double factor = a[i][k] / a[k][k];
      for (std::size_t j = k; j < kN; ++j) a[i][j] -= factor * a[k][j];
      b[i] -= factor * b[k];
    }
  }
  for (std::size_t k = kN; k-- > 0;) {
    double sum = b[k];
    for (std::size_t j = k + 1; j < kN; ++j) sum -= a[k][j] * b[j];
    b[k] = sum / a[k][k];
  }
  return std::all_of(b, b + kN, [](double v) { return std::isfinite(v); });
}

// The whole stance's variation R Phi^-1 R Phi d for a touchdown variation d; false when Phi
// is singular.
bool WholeStanceVariation(const Matrix phi, const double* d, double* end) {
  double reflected[kN];
  for (std::size_t i = 0; i < kN; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < kN; ++j) sum += phi[i][j] * d[j];
    reflected[i] = kReversal[i] * sum;
  }
  Matrix lu;
  std::copy(&phi[0][0], &phi[0][0] + kN * kN, &lu[0][0]);
  if (!Solve(lu, reflected)) return false;
  for (std::size_t i = 0; i < kN; ++i) end[i] = kReversal[i] * reflected[i];
  return true;
}

// Phi = d x(t_mid) / d x(0) from the three integrated columns (theta, l_dot, theta_dot) and the
// flow's own direction: Phi f(x0) = f(x(t_mid)), f = (l_dot, theta_dot, l_ddot, theta_ddot), so
// the l column is (f(x(t_mid)) - sum_j>0 f_j(x0) Phi e_j) / l_dot(0). l_dot(0) < 0 at any
// touchdown that starts a stance.
void TransitionMatrix(const StanceConstants& c, const StanceStart& start, const StanceState& mid,
                      Matrix phi) {
  const double l0 = c.leg_length_m;
  const StanceAccelerations a0 = ComputeAccelerations(
      c, l0, start.angle_rad, start.length_rate_m_per_s, start.angle_rate_rad_per_s);
  const double f0[kN] = {start.length_rate_m_per_s, start.angle_rate_rad_per_s, a0.length_m_per_s2,
                         a0.angle_rad_per_s2};
  const StanceAccelerations a1 =
      ComputeAccelerations(c, mid[kLength], mid[kAngle], mid[kLengthRate], mid[kAngleRate]);
  const double f1[kN] = {mid[kLengthRate], mid[kAngleRate], a1.length_m_per_s2,
                         a1.angle_rad_per_s2};
  for (std::size_t i = 0; i < kN; ++i) {
    double rest = f1[i];
    for (std::size_t j = kAngle; j <= kAngleRate; ++j) {
      phi[i][j] = mid[TangentIndex(i, j)];
      rest -= f0[j] * phi[i][j];
    }
    phi[i][kLength] = rest / f0[kLength];
  }
}

}  // namespace

constexpr EnumNames<StabilityStatus, 4> kStabilityStatuses = {{{StabilityStatus::kNotRequested, "not_requested"},
                                                               {StabilityStatus::kNotDefined, "not_defined"},
                                                               {StabilityStatus::kOk, "ok"},
                                                               {StabilityStatus::kFailed, "failed"}}};

std::string_view Name(StabilityStatus status) { return NameIn(kStabilityStatuses, status); }

namespace {

const StabilityTolerance& ToleranceOf(const SolverOptions& solver) {
  return solver.integrator == IntegratorKind::kCvodeAdams ? kCvodeStabilityTolerance
                                                          : kArkodeStabilityTolerance;
}

}  // namespace

double StabilityRtol(const SolverOptions& solver) {
  const StabilityTolerance& t = ToleranceOf(solver);
  return std::min(t.factor * solver.rtol, t.cap);
}

std::optional<double> StabilityStopTime(const SolverOptions& solver, double mid_stance_s) {
  if (!ToleranceOf(solver).to_known_mid_stance) return std::nullopt;
  return mid_stance_s;
}

bool SelfStable(const ApexStability& stability) {
  return stability.status == StabilityStatus::kOk && std::abs(stability.eigenvalue) < 1.0;
}

namespace {

// J and lambda from a pass's trace (touchdown `start` to the symmetric mid-stance).
ApexStability FromPass(const HopperParams& params, const GaitParams& gait,
                       const StanceConstants& constants, const StanceStart& start,
                       const StanceTrace& trace) {
  ApexStability result;
  result.status = StabilityStatus::kFailed;
  result.steps = trace.steps;
  result.rhs_evals = trace.rhs_evals;
  if (trace.outcome != StanceOutcome::kReachedStop) return result;
  // With no guards, only the end state can say the pass followed the solved gait: at its
  // mid-stance the leg is vertical (theta within the gait tolerance, plus this integration's
  // error, far below this bound) and not collapsed.
  if (!(std::abs(trace.mid[kAngle]) < kMidStanceAngleBound) ||
      !(trace.mid[kLength] > kCollapseFraction * params.robot.leg_length_m)) {
    return result;
  }

  Matrix phi;
  TransitionMatrix(constants, start, trace.mid, phi);
  const TouchdownJacobian td = ComputeTouchdownJacobian(params.robot, gait);
  const double by_h[kN] = {0.0, 0.0, td.dldot_dh, td.dthetadot_dh};
  const double by_xdot[kN] = {0.0, 0.0, td.dldot_dxdot, td.dthetadot_dxdot};
  StanceColumns columns{};
  if (!WholeStanceVariation(phi, by_h, columns.dh) ||
      !WholeStanceVariation(phi, by_xdot, columns.dxdot)) {
    return result;
  }

  // The symmetric stance lifts off at R(touchdown state).
  StanceState liftoff{};
  liftoff[kLength] = params.robot.leg_length_m;
  liftoff[kAngle] = -start.angle_rad;
  liftoff[kLengthRate] = -start.length_rate_m_per_s;
  liftoff[kAngleRate] = start.angle_rate_rad_per_s;
  const StanceAccelerations a = ComputeAccelerations(constants, liftoff[kLength], liftoff[kAngle],
                                                     liftoff[kLengthRate], liftoff[kAngleRate]);
  result.jacobian = ChainApexJacobian(liftoff, a, columns, params.robot.gravity_m_per_s2);
  result.eigenvalue = Trace(result.jacobian) - 1.0;
  if (!std::isfinite(result.eigenvalue)) return result;
  result.status = StabilityStatus::kOk;
  return result;
}

}  // namespace

ApexStability ComputeApexStability(const HopperParams& params, const GaitParams& gait,
                                   double apex_speed_m_per_s, std::optional<double> mid_stance_s,
                                   StanceIntegrator& integrator, double rtol) {
  const StanceConstants constants = MakeStanceConstants(params);
  const StanceStart start = MakeStanceStart(params.robot, gait, apex_speed_m_per_s);
  const StanceTrace trace =
      mid_stance_s ? integrator.IntegrateFor(constants, start, *mid_stance_s,
                                             StanceVariations::kTangent, rtol)
                   : integrator.Integrate(constants, start, StanceStop::kMidStance,
                                          StanceVariations::kTangent, rtol);
  return FromPass(params, gait, constants, start, trace);
}

std::vector<ApexStability> ComputeApexStabilities(const HopperParams& params,
                                                  std::span<const StabilityRequest> gaits,
                                                  StanceIntegrator& integrator, double rtol) {
  const StanceConstants constants = MakeStanceConstants(params);
  std::vector<ApexStability> results;
  results.reserve(gaits.size());
  for (std::size_t first = 0; first < gaits.size(); first += kEnsembleMembers) {
    const std::size_t n = std::min(kEnsembleMembers, gaits.size() - first);
    StanceStart starts[kEnsembleMembers];
    double durations[kEnsembleMembers];
    StanceTrace traces[kEnsembleMembers];
    for (std::size_t m = 0; m < n; ++m) {
      const StabilityRequest& g = gaits[first + m];
      starts[m] = MakeStanceStart(params.robot, g.gait, g.apex_speed_m_per_s);
      durations[m] = g.mid_stance_s;
    }
    integrator.IntegrateEnsembleFor(constants, std::span(starts, n), std::span(durations, n), rtol,
                                    std::span(traces, n));
    for (std::size_t m = 0; m < n; ++m) {
      results.push_back(FromPass(params, gaits[first + m].gait, constants, starts[m], traces[m]));
    }
  }
  return results;
}

}  // namespace hopsweep::model
