#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/model/apex_stability.h"
#include "core/model/enum_names.h"
#include "core/model/gait_solver.h"
#include "core/model/params.h"
#include "core/model/workspace.h"

// One sample: the passive gait for (h, theta0) and everything a researcher reads off it: the
// energy bill per metre, the motor's demands and feasibility, and the full model's flight
// diagnostics. Computing a sample never throws for a physics outcome; those are statuses.

namespace hopsweep::model {

enum class SampleStatus {
  kOk,
  kNoPeriodicGait,    // no x_dot0 gives a symmetric stance
  kFalls,             // the stance falls over or collapses near the symmetric x_dot0
  kMotorSaturates,    // gait exists, but |l_dot| somewhere in stance needs V > V_max
  kIntegratorFailed,  // the integrator gave up (error flag, step budget, no event)
};

// Each status's name at the edges (SQL, JSON, CSV): the one table Name and ParseSampleStatus
// (sample_fields.h) read.
inline constexpr EnumNames<SampleStatus, 5> kSampleStatusNames = {{{SampleStatus::kOk, "ok"},
                                                                   {SampleStatus::kNoPeriodicGait, "no_periodic_gait"},
                                                                   {SampleStatus::kFalls, "falls"},
                                                                   {SampleStatus::kMotorSaturates, "motor_saturates"},
                                                                   {SampleStatus::kIntegratorFailed, "integrator_failed"}}};
std::string_view Name(SampleStatus status);

struct SolverStats {
  int iterations = 0;      // root-finder iterations
  int integrations = 0;    // half-stance integrations
  long steps = 0;          // integrator steps
  long rhs_evals = 0;      // right-hand-side evaluations
  bool used_fallback = false;
  double residual_rad = 0.0;  // theta at mid-stance of the accepted gait
  long stability_steps = 0;      // of the stability integration (not in `integrations`/`steps`)
  long stability_rhs_evals = 0;
  double measured_curvature = 0.0;  // GaitSolution::measured_curvature, for the next warm start
};

struct Sample {
  SampleStatus status = SampleStatus::kIntegratorFailed;
  std::string message;            // why, when status != kOk
  // The gait.
  double apex_speed_m_per_s = 0;  // x_dot0
  double stance_time_s = 0;       // T_s
  double flight_time_s = 0;       // T_f
  double stance_distance_m = 0;   // x_s = 2 L sin(theta0)
  double flight_distance_m = 0;   // x_f = x_dot0 T_f
  double touchdown_length_rate_m_per_s = 0;  // l_dot at touchdown (negative)
  double touchdown_angle_rate_rad_per_s = 0; // theta_dot at touchdown
  double max_length_rate_m_per_s = 0;        // max |l_dot| over the stance
  double min_leg_length_m = 0;               // l at mid-stance
  // The energy bill.
  double total_damping_N_s_per_m = 0;        // b_tot
  double length_rate_integral_m2_per_s = 0;  // p = integral of l_dot^2 over the stance
  double touchdown_loss_J = 0;               // at-rest impact loss (0 when matched)
  double stance_energy_J = 0;                // e_s = b_tot p (+ impact loss)
  double energy_per_metre_J_per_m = 0;       // e_hat = e_s / (x_s + x_f)
  // The motor.
  double touchdown_voltage_V = 0;            // V needed at touchdown
  double peak_voltage_V = 0;                 // V needed at max |l_dot|
  double peak_current_A = 0;
  bool feasible_touchdown = true;            // paper's test: V(l_dot0) <= V_max
  bool feasible_stance = true;               // whole-stance test: V(max |l_dot|) <= V_max
  // Self-stability under the fixed touchdown angle (apex_stability.h), when
  // SolverOptions::stability asks for it and the sample has a gait.
  StabilityStatus stability = StabilityStatus::kNotRequested;
  double apex_eigenvalue = 0;   // lambda, the apex map's non-unit eigenvalue; 0 unless kOk
  bool self_stable = false;     // |lambda| < 1; false unless kOk
  ApexJacobian apex_jacobian;   // d(h', x_dot')/d(h, x_dot) at the gait; zero unless kOk
  // Full model only (0 for the SLIP).
  double hip_torque_peak_Nm = 0;
  // matched: max - min of the periodic body pitch over the whole hop (pitch.h); at_rest (no
  // periodic pitch exists): over the flight, from phi_dot = 0 at liftoff.
  double pitch_excursion_rad = 0;
  double stance_pitch_rate_rad_per_s = 0;  // matched: Omega of the periodic pitch
  SolverStats stats;
};

// When a sample's apex stability is computed: inside ComputeSample, or later for several
// samples of a line at once (FillStabilities: the passes as one ODE system).
enum class StabilityTiming { kNow, kDeferred };

// params and gait must have passed Validate(). guess warm-starts the gait solve (WarmStart).
// With kDeferred and params.solver.stability, a sample with a gait keeps stability
// kNotRequested until FillStabilities fills it.
Sample ComputeSample(const HopperParams& params, const GaitParams& gait, Workspace& workspace,
                     std::optional<GaitGuess> guess = std::nullopt,
                     StabilityTiming timing = StabilityTiming::kNow);

// The apex stability of samples[i] (computed by ComputeSample with kDeferred at gaits[i], all
// with these params but for the gait) for every sample that still needs one, kEnsembleMembers
// of them at a time as one ODE system where the integrator's pass runs to a known time (ARKODE;
// CVODE, one at a time). A sample's numbers then depend in their last bits on the samples it is
// batched with: callers batch a line's samples in its order, so a job computes the same bits
// every time.
void FillStabilities(const HopperParams& params, std::span<const GaitParams> gaits,
                     std::span<Sample> samples, Workspace& workspace);

}  // namespace hopsweep::model
