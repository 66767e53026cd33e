#pragma once

#include <array>
#include <memory>
#include <span>

#include "core/model/params.h"
#include "core/model/stance_dynamics.h"
#include "core/model/sundials_handles.h"

// One stance integration from touchdown, with event detection, behind an interface with a
// CVODE and an ARKODE implementation (the benchmark compares them at equal accuracy).
// An implementation owns its SUNDIALS memory and re-initialises it per call: never
// re-created, so one instance per thread serves a whole sweep.

namespace hopsweep::model {

struct StanceStart {
  double angle_rad;                  // theta at touchdown (= -theta0).
  double length_rate_m_per_s;        // l_dot at touchdown.
  double angle_rate_rad_per_s;       // theta_dot at touchdown.
  double length_rate_sensitivity;    // d l_dot0 / d x_dot0 (used with sensitivities only).
  double angle_rate_sensitivity;     // d theta_dot0 / d x_dot0, 1/m.
};

enum class StanceStop {
  kMidStance,  // Stop at l_dot = 0 (half a stance; the gait solver's evaluation).
  kLiftoff,    // Continue to l = L with l_dot > 0 (tests and diagnostics).
};

// What the integration carries besides the five states (stance_dynamics.h has the layouts).
enum class StanceVariations {
  kNone,       // the states only
  kApexSpeed,  // d(state)/d(x_dot0): the gait solver's Newton derivative
  kTangent,    // three columns of the transition matrix of (l, theta, l_dot, theta_dot) (I seeds)
};

enum class StanceOutcome {
  kReachedStop,     // Mid-stance (or liftoff, for kLiftoff) reached.
  kFellForward,     // theta reached +90 deg first.
  kFellBackward,    // theta reached -90 deg first.
  kCollapsed,       // l fell below kCollapseFraction * L first.
  kTimedOut,        // No event before the stop time.
  kIntegratorError, // The integrator returned an error flag (see error_flag).
};

// The leg counts as collapsed (the body hits the ground) below this fraction of L.
inline constexpr double kCollapseFraction = 0.02;

using StanceState = std::array<double, kStanceStateWithTangentSize>;

struct StanceTrace {
  StanceOutcome outcome = StanceOutcome::kIntegratorError;
  int error_flag = 0;
  double mid_time_s = 0.0;   // t at l_dot = 0.
  StanceState mid{};         // State at l_dot = 0.
  // l_dot where l_ddot crosses zero upwards during compression: the largest |l_dot| of the
  // stance when it happens after touchdown (NOTES.md); unset when |l_dot| peaks at touchdown.
  bool peak_speed_after_touchdown = false;
  double peak_length_rate_m_per_s = 0.0;
  double peak_length_rate_sensitivity = 0.0;  // d l_dot / d x_dot0 there (kApexSpeed only)
  double liftoff_time_s = 0.0;  // Only for StanceStop::kLiftoff.
  StanceState liftoff{};
  long steps = 0;
  long rhs_evals = 0;
};

class StanceIntegrator {
 public:
  virtual ~StanceIntegrator() = default;
  virtual StanceTrace Integrate(const StanceConstants& constants, const StanceStart& start,
                                StanceStop stop, StanceVariations variations, double rtol) = 0;
  // The same stance from touchdown to t = duration_s with no event functions at all (no
  // guards either): a second pass over a half stance whose mid-stance time is already known
  // (the apex stability's, after the gait solve found it). The state at duration_s is in `mid`
  // and mid_time_s = duration_s; outcome kReachedStop, or kIntegratorError.
  virtual StanceTrace IntegrateFor(const StanceConstants& constants, const StanceStart& start,
                                   double duration_s, StanceVariations variations,
                                   double rtol) = 0;
  // IntegrateFor with the tangent for up to kEnsembleMembers stances of one robot at once, as
  // one ODE system: member i in its own scaled time s = t / durations[i], so that every member
  // ends at s = 1, and the error test on the largest member norm (small_vector.h), so that each
  // member passes its own test at every accepted step. The steps are shared: ARKODE's work per
  // step is paid once for all. traces[i] is member i's; steps and rhs_evals are the system's.
  virtual void IntegrateEnsembleFor(const StanceConstants& constants,
                                    std::span<const StanceStart> starts,
                                    std::span<const double> durations_s, double rtol,
                                    std::span<StanceTrace> traces) = 0;
};

std::unique_ptr<StanceIntegrator> MakeStanceIntegrator(IntegratorKind kind,
                                                       const SundialsContext& context);

// Shared by both implementations: the right-hand side and event functions handed to SUNDIALS,
// and the per-state absolute tolerances.
namespace stance_callbacks {

struct UserData {
  StanceConstants constants;
  std::size_t size;      // of one member
  double rtol;
  const double* abstol;  // size entries (SetAbsoluteTolerances)
  // An ensemble (EnsembleRhs): `members` states of `size`, member i's time scaled by
  // time_scales[i]; the first step is set for the longest (time_scale, its largest).
  std::size_t members = 1;
  const double* time_scales = nullptr;
  double time_scale = 1.0;
};

inline constexpr int kRootCount = 5;
enum RootIndex { kRootMidStance = 0, kRootPeakSpeed, kRootFall, kRootCollapse, kRootLiftoff };
inline constexpr int kRootDirections[kRootCount] = {+1, +1, -1, -1, +1};

int Rhs(double t, N_Vector y, N_Vector ydot, void* user_data);
int EnsembleRhs(double s, N_Vector y, N_Vector ydot, void* user_data);
int Roots(double t, N_Vector y, double* g, void* user_data);
void SetAbsoluteTolerances(const StanceConstants& c, double rtol, std::size_t size, N_Vector atol);
// The integrators' error weights, 1 / (rtol |y_i| + abstol_i): what their own SV tolerances
// compute to the bit, in one loop instead of four vector operations per step.
int ErrorWeights(N_Vector y, N_Vector ewt, void* user_data);
int EnsembleErrorWeights(N_Vector y, N_Vector ewt, void* user_data);
double StopTime(const StanceConstants& c);
// size selects the variations (StateSize): kApexSpeed is seeded from `start`, kTangent with
// the unit vectors.
void LoadStart(const StanceConstants& c, const StanceStart& start, std::size_t size, N_Vector y);
void LoadStart(const StanceConstants& c, const StanceStart& start, std::size_t size, double* y);
std::size_t StateSize(StanceVariations variations);
void SilenceErrors(int, const char*, const char*, char*, void*);

}  // namespace stance_callbacks
}  // namespace hopsweep::model
