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

void SundialsStanceIntegrator::SetTolerances(Slot slot, const StanceConstants& constants,
                                             double rtol) {
  const int i = static_cast<int>(slot);
  const bool tolerances_changed =
      rtol != last_rtol_[i] || !SameConstants(constants, last_constants_[i]);
  if (tolerances_changed) {
    stance_callbacks::SetAbsoluteTolerances(constants, rtol, MemberSize(slot), AbsTol(slot));
    last_rtol_[i] = rtol;
    last_constants_[i] = constants;
  }
  data_ = {constants, MemberSize(slot), rtol, N_VGetArrayPointer(AbsTol(slot))};
}

double SundialsStanceIntegrator::Prepare(Slot slot, const StanceConstants& constants,
                                         const StanceStart& start, double rtol,
                                         double stop_time) {
  SetTolerances(slot, constants, rtol);
  stance_callbacks::LoadStart(constants, start, Size(slot), State(slot));
  Reset(slot, &data_, stop_time);
  return stop_time;
}

void SundialsStanceIntegrator::IntegrateEnsembleFor(const StanceConstants& constants,
                                                    std::span<const StanceStart> starts,
                                                    std::span<const double> durations_s,
                                                    double rtol, std::span<StanceTrace> traces) {
  const Slot slot = Slot::kTangentEnsemble;
  const std::size_t n = std::min({starts.size(), durations_s.size(), traces.size()});
  if (n == 0) return;
  if (n > kEnsembleMembers) {
    for (StanceTrace& t : traces) t.outcome = StanceOutcome::kIntegratorError;
    return;
  }
  SetTolerances(slot, constants, rtol);
  const std::size_t member = MemberSize(slot);
  double* y = N_VGetArrayPointer(State(slot));
  double longest = 0.0;
  for (std::size_t m = 0; m < kEnsembleMembers; ++m) {
    // Fewer members than places: the last one is repeated; its copies have its errors, so they
    // change neither the steps nor the error test.
    const std::size_t from = std::min(m, n - 1);
    stance_callbacks::LoadStart(constants, starts[from], member, y + m * member);
    ensemble_scales_[m] = durations_s[from];
    longest = std::max(longest, durations_s[from]);
  }
  data_.members = kEnsembleMembers;
  data_.time_scales = ensemble_scales_;
  data_.time_scale = longest;
  Reset(slot, &data_, 1.0);
  double s = 0.0;
  int flag = 0;
  const bool reached = Advance(slot, 1.0, &s, &flag) == StepResult::kReachedStopTime;
  long steps = 0, rhs_evals = 0;
  GetStats(slot, &steps, &rhs_evals);
  for (std::size_t m = 0; m < n; ++m) {
    StanceTrace& trace = traces[m];
    trace = StanceTrace{};
    trace.steps = steps;
    trace.rhs_evals = rhs_evals;
    if (!reached) {
      trace.outcome = StanceOutcome::kIntegratorError;
      trace.error_flag = flag;
      continue;
    }
    trace.outcome = StanceOutcome::kReachedStop;
    trace.mid_time_s = durations_s[m];
    std::copy(y + m * member, y + (m + 1) * member, trace.mid.begin());
  }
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
