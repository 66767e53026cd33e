#include "core/model/sample.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/model/flight.h"
#include "core/model/gait_solver.h"
#include "core/model/motor.h"
#include "core/model/pitch.h"

namespace hopsweep::model {
namespace {

SampleStatus ToSampleStatus(GaitStatus status) {
  switch (status) {
    case GaitStatus::kOk: return SampleStatus::kOk;
    case GaitStatus::kNoPeriodicGait: return SampleStatus::kNoPeriodicGait;
    case GaitStatus::kFalls: return SampleStatus::kFalls;
    case GaitStatus::kIntegratorFailed: return SampleStatus::kIntegratorFailed;
  }
  return SampleStatus::kIntegratorFailed;
}

void FillMotor(const HopperParams& params, Sample& s) {
  const RobotParams& robot = params.robot;
  const MotorParams& motor = params.motor;
  s.touchdown_voltage_V = CompensatingVoltage(robot, motor, s.touchdown_length_rate_m_per_s);
  s.peak_voltage_V = CompensatingVoltage(robot, motor, s.max_length_rate_m_per_s);
  s.peak_current_A = CompensatingCurrent(robot, motor, s.max_length_rate_m_per_s);
  if (motor.max_voltage_V) {
    s.feasible_touchdown = s.touchdown_voltage_V <= *motor.max_voltage_V;
    s.feasible_stance = s.peak_voltage_V <= *motor.max_voltage_V;
  }
}

void ApplyStability(const ApexStability& a, Sample& s) {
  s.stability = a.status;
  s.stats.stability_steps = a.steps;
  s.stats.stability_rhs_evals = a.rhs_evals;
  if (a.status != StabilityStatus::kOk) return;
  s.apex_eigenvalue = a.eigenvalue;
  s.self_stable = SelfStable(a);
  s.apex_jacobian = a.jacobian;
}

// The at_rest variant bills an impact the stance then ignores (docs/model.md §5): its passive
// gait is a fixed point of no consistent map, so it has no eigenvalue.
bool StabilityDefined(const HopperParams& params) {
  return !(params.model.kind == ModelKind::kFull && params.model.touchdown == TouchdownKind::kAtRest);
}

void FillStability(const HopperParams& params, const GaitParams& gait, Workspace& workspace,
                   Sample& s) {
  if (!StabilityDefined(params)) {
    s.stability = StabilityStatus::kNotDefined;
    return;
  }
  ApplyStability(ComputeApexStability(params, gait, s.apex_speed_m_per_s,
                                      StabilityStopTime(params.solver, 0.5 * s.stance_time_s),
                                      workspace.Integrator(params.solver.integrator),
                                      StabilityRtol(params.solver)),
                 s);
}

// The samples ComputeSample reaches the end of (it returns early without a gait).
bool ReachedTheEnd(const Sample& s) {
  return s.status == SampleStatus::kOk || s.status == SampleStatus::kMotorSaturates;
}

}  // namespace

std::string_view Name(SampleStatus status) { return NameIn(kSampleStatusNames, status); }

Sample ComputeSample(const HopperParams& params, const GaitParams& gait, Workspace& workspace,
                     std::optional<GaitGuess> guess, StabilityTiming timing) {
  const RobotParams& robot = params.robot;
  const GaitSolution gait_solution = SolvePassiveGait(
      params, gait, workspace.Integrator(params.solver.integrator), guess);

  Sample s;
  s.status = ToSampleStatus(gait_solution.status);
  s.message = gait_solution.message;
  s.stats = SolverStats{gait_solution.iterations, gait_solution.integrations,
                        gait_solution.steps,      gait_solution.rhs_evals,
                        gait_solution.used_fallback, gait_solution.residual_rad};
  s.stats.measured_curvature = gait_solution.measured_curvature;
  if (gait_solution.status != GaitStatus::kOk) return s;

  const double theta0 = gait.touchdown_angle_rad;
  const StanceTrace& half = gait_solution.half_stance;
  s.apex_speed_m_per_s = gait_solution.apex_speed_m_per_s;
  s.stance_time_s = 2.0 * half.mid_time_s;
  s.flight_time_s = FlightTime(robot, gait);
  s.stance_distance_m = 2.0 * robot.leg_length_m * std::sin(theta0);
  // A symmetric stance lifts off with the touchdown's horizontal speed.
  s.flight_distance_m = s.apex_speed_m_per_s * s.flight_time_s;
  s.touchdown_length_rate_m_per_s = gait_solution.start.length_rate_m_per_s;
  s.touchdown_angle_rate_rad_per_s = gait_solution.start.angle_rate_rad_per_s;
  s.max_length_rate_m_per_s = std::abs(s.touchdown_length_rate_m_per_s);
  if (half.peak_speed_after_touchdown) {
    s.max_length_rate_m_per_s =
        std::max(s.max_length_rate_m_per_s, std::abs(half.peak_length_rate_m_per_s));
  }
  s.min_leg_length_m = half.mid[kLength];

  s.total_damping_N_s_per_m = TotalDamping(robot, params.motor);
  s.length_rate_integral_m2_per_s = 2.0 * half.mid[kWork];
  s.stance_energy_J = s.total_damping_N_s_per_m * s.length_rate_integral_m2_per_s;

  if (params.model.kind == ModelKind::kFull) {
    const bool at_rest = params.model.touchdown == TouchdownKind::kAtRest;
    const double rate = s.touchdown_angle_rate_rad_per_s;
    if (at_rest) s.touchdown_loss_J = AtRestTouchdownLoss(robot, rate);
    const LegSwingDiagnostics swing =
        ComputeLegSwing(robot, theta0, s.flight_time_s, rate, at_rest ? 0.0 : rate);
    s.hip_torque_peak_Nm = swing.hip_torque_peak_Nm;
    if (at_rest) {
      s.pitch_excursion_rad = swing.flight_pitch_excursion_rad;
    } else {
      // The symmetric stance lifts off with the touchdown rate: v0 = v1.
      const PitchCycle pitch = PeriodicPitch(
          robot, HopTimeline{theta0, s.stance_time_s, s.flight_time_s, rate, rate});
      s.pitch_excursion_rad = pitch.excursion_rad;
      s.stance_pitch_rate_rad_per_s = pitch.stance_rate_rad_per_s;
    }
  }
  s.stance_energy_J += s.touchdown_loss_J;
  s.energy_per_metre_J_per_m = s.stance_energy_J / (s.stance_distance_m + s.flight_distance_m);

  FillMotor(params, s);
  if (!s.feasible_stance) {
    s.status = SampleStatus::kMotorSaturates;
    s.message = "friction compensation needs " + std::to_string(s.peak_voltage_V) +
                " V at max |l_dot|, above V_max";
  }
  if (params.solver.stability && timing == StabilityTiming::kNow) {
    FillStability(params, gait, workspace, s);
  }
  return s;
}

void FillStabilities(const HopperParams& params, std::span<const GaitParams> gaits,
                     std::span<Sample> samples, Workspace& workspace) {
  if (!params.solver.stability) return;
  std::vector<StabilityRequest> requests;
  std::vector<std::size_t> requested;
  for (std::size_t i = 0; i < samples.size() && i < gaits.size(); ++i) {
    Sample& s = samples[i];
    if (!ReachedTheEnd(s) || s.stability != StabilityStatus::kNotRequested) continue;
    const std::optional<double> stop = StabilityStopTime(params.solver, 0.5 * s.stance_time_s);
    if (!StabilityDefined(params) || !stop) {
      FillStability(params, gaits[i], workspace, s);  // not defined, or CVODE: one at a time
      continue;
    }
    requests.push_back({gaits[i], s.apex_speed_m_per_s, *stop});
    requested.push_back(i);
  }
  const std::vector<ApexStability> results =
      ComputeApexStabilities(params, requests, workspace.Integrator(params.solver.integrator),
                             StabilityRtol(params.solver));
  for (std::size_t k = 0; k < results.size(); ++k) ApplyStability(results[k], samples[requested[k]]);
}

}  // namespace hopsweep::model
