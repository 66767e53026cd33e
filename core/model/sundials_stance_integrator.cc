#include "core/model/sundials_stance_integrator.h"

#include <algorithm>
#include <cmath>

namespace hopsweep::model {
namespace {

bool SameConstants(const StanceConstants& a, const StanceConstants& b) {
  return a.gravity_m_per_s2 == b.gravity_m_per_s2 && a.k_over_m_per_s2 == b.k_over_m_per_s2 &&
         a.leg_length_m == b.leg_length_m && a.inertia_ratio_m2 == b.inertia_ratio_m2;
}

void CopyState(N_Vector from, std::size_t size, StanceState& to) {
  const double* s = N_VGetArrayPointer(from);
  std::copy(s, s + size, to.begin());
}

}  // namespace

SundialsStanceIntegrator::SundialsStanceIntegrator(const SundialsContext& context) {
  for (Slot slot : kSlots) {
    const int i = static_cast<int>(slot);
    state_[i] = MakeStateVector(Size(slot), context);
    abstol_[i] = MakeStateVector(Size(slot), context);
    N_VConst(0.0, state_[i].get());
  }
}

double SundialsStanceIntegrator::Prepare(Slot slot, const StanceConstants& constants,
                                         const StanceStart& start, double rtol,
                                         double stop_time) {
  const int i = static_cast<int>(slot);
  const std::size_t size = Size(slot);
  const bool tolerances_changed =
      rtol != last_rtol_[i] || !SameConstants(constants, last_constants_[i]);
  if (tolerances_changed) {
    stance_callbacks::SetAbsoluteTolerances(constants, rtol, size, AbsTol(slot));
    last_rtol_[i] = rtol;
    last_constants_[i] = constants;
  }
  data_ = {constants, size, rtol, N_VGetArrayPointer(AbsTol(slot))};
  stance_callbacks::LoadStart(constants, start, size, State(slot));
  Reset(slot, &data_, stop_time);
  return stop_time;
}

StanceTrace SundialsStanceIntegrator::IntegrateFor(const StanceConstants& constants,
                                                   const StanceStart& start, double duration_s,
                                                   StanceVariations variations, double rtol) {
  const Slot slot = static_cast<Slot>(static_cast<int>(variations) + kVariationsCount);
  Prepare(slot, constants, start, rtol, duration_s);
  StanceTrace trace;
  double t = 0.0;
  int flag = 0;
  // No events: one call runs to the stop time (a step never passes it).
  if (Advance(slot, duration_s, &t, &flag) == StepResult::kReachedStopTime) {
    trace.outcome = StanceOutcome::kReachedStop;
    trace.mid_time_s = t;
    CopyState(State(slot), Size(slot), trace.mid);
  } else {
    trace.outcome = StanceOutcome::kIntegratorError;
    trace.error_flag = flag;
  }
  GetStats(slot, &trace.steps, &trace.rhs_evals);
  return trace;
}

StanceTrace SundialsStanceIntegrator::Integrate(const StanceConstants& constants,
                                                const StanceStart& start, StanceStop stop,
                                                StanceVariations variations, double rtol) {
  const Slot slot = static_cast<Slot>(variations);
  const std::size_t size = Size(slot);
  const double stop_time =
      Prepare(slot, constants, start, rtol, stance_callbacks::StopTime(constants));

  StanceTrace trace;
  bool mid_reached = false;
  for (;;) {
    double t = 0.0;
    int flag = 0;
    const StepResult result = Advance(slot, stop_time, &t, &flag);
    if (result == StepResult::kError) {
      trace.outcome = StanceOutcome::kIntegratorError;
      trace.error_flag = flag;
      break;
    }
    if (result == StepResult::kReachedStopTime) {
      trace.outcome = StanceOutcome::kTimedOut;
      break;
    }
    int roots[stance_callbacks::kRootCount] = {};
    GetRootsFound(slot, roots);
    const double* s = N_VGetArrayPointer(State(slot));
    using namespace stance_callbacks;
    if (roots[kRootFall] != 0) {
      trace.outcome = s[kAngle] > 0.0 ? StanceOutcome::kFellForward : StanceOutcome::kFellBackward;
      break;
    }
    if (roots[kRootCollapse] != 0) {
      trace.outcome = StanceOutcome::kCollapsed;
      break;
    }
    if (roots[kRootPeakSpeed] != 0 && !mid_reached && !trace.peak_speed_after_touchdown) {
      trace.peak_speed_after_touchdown = true;
      trace.peak_length_rate_m_per_s = s[kLengthRate];
      if (slot == Slot::kWithSensitivity) {
        trace.peak_length_rate_sensitivity = s[kSensLengthRate];
      }
    }
    if (roots[kRootMidStance] != 0 && !mid_reached) {
      mid_reached = true;
      trace.mid_time_s = t;
      CopyState(State(slot), size, trace.mid);
      if (stop == StanceStop::kMidStance) {
        trace.outcome = StanceOutcome::kReachedStop;
        break;
      }
    }
    if (roots[kRootLiftoff] != 0 && mid_reached) {
      trace.liftoff_time_s = t;
      CopyState(State(slot), size, trace.liftoff);
      trace.outcome = StanceOutcome::kReachedStop;
      break;
    }
  }
  GetStats(slot, &trace.steps, &trace.rhs_evals);
  return trace;
}

}  // namespace hopsweep::model
