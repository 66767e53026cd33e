#include <arkode/arkode_erkstep.h>

#include <cmath>

#include "core/model/sundials_stance_integrator.h"

// ARKODE's explicit Runge-Kutta stepper with the Dormand-Prince 5(4) table.

namespace hopsweep::model {
namespace {

struct ArkodeMemoryDeleter {
  void operator()(void* memory) const { ERKStepFree(&memory); }
};
using UniqueArkodeMemory = std::unique_ptr<void, ArkodeMemoryDeleter>;

constexpr long kMaxSteps = 20000;

// The first step, as a fraction of rtol^(1/5) sqrt(m/k) (DP5's local error grows as h^5, and a
// stance lasts ~pi sqrt(m/k)). ARKODE's own estimate starts ~1e-11 s, eight decades below the
// steps it settles on, and spends ~9 of a half-stance's ~40 steps climbing; this start is about
// a twentieth of the settled step, so it passes its error test and the climb is short (the
// fraction that takes fewest steps, docs/benchmarks.md). Error control is unchanged: a start
// too large would only cost a rejected step.
constexpr double kFirstStepFraction = 0.1;

class ArkodeStanceIntegrator final : public SundialsStanceIntegrator {
 public:
  explicit ArkodeStanceIntegrator(const SundialsContext& context)
      : SundialsStanceIntegrator(context) {
    for (Slot slot : kSlots) {
      const int i = static_cast<int>(slot);
      void* memory = ERKStepCreate(RhsOf(slot), 0.0, State(slot), context.get());
      CheckSetup(memory, "ERKStepCreate");
      memory_[i].reset(memory);
      CheckSetup(ERKStepSetTableNum(memory, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
      CheckSetup(ERKStepWFtolerances(memory, WeightsOf(slot)),
                 "ERKStepWFtolerances");
      if (HasEvents(slot)) {
        CheckSetup(ERKStepRootInit(memory, stance_callbacks::kRootCount, stance_callbacks::Roots),
                   "ERKStepRootInit");
        int directions[stance_callbacks::kRootCount];
        std::copy(std::begin(stance_callbacks::kRootDirections),
                  std::end(stance_callbacks::kRootDirections), directions);
        CheckSetup(ERKStepSetRootDirection(memory, directions), "ERKStepSetRootDirection");
        CheckSetup(ERKStepSetNoInactiveRootWarn(memory), "ERKStepSetNoInactiveRootWarn");
      }
      CheckSetup(ERKStepSetMaxNumSteps(memory, kMaxSteps), "ERKStepSetMaxNumSteps");
      CheckSetup(ERKStepSetErrHandlerFn(memory, stance_callbacks::SilenceErrors, nullptr),
                 "ERKStepSetErrHandlerFn");
    }
  }

 private:
  void* Memory(Slot slot) { return memory_[static_cast<int>(slot)].get(); }

  void Reset(Slot slot, stance_callbacks::UserData* data, double stop_time) override {
    void* memory = Memory(slot);
    CheckSetup(ERKStepReInit(memory, RhsOf(slot), 0.0, State(slot)), "ERKStepReInit");
    CheckSetup(ERKStepSetUserData(memory, data), "ERKStepSetUserData");
    CheckSetup(ERKStepSetStopTime(memory, stop_time), "ERKStepSetStopTime");
    // In an ensemble's scaled time (time_scale: its longest member's end) the step is shorter.
    const double first_step = kFirstStepFraction * std::pow(data->rtol, 0.2) /
                              std::sqrt(data->constants.k_over_m_per_s2) / data->time_scale;
    CheckSetup(ERKStepSetInitStep(memory, first_step), "ERKStepSetInitStep");
  }

  StepResult Advance(Slot slot, double stop_time, double* t, int* flag) override {
    *flag = ERKStepEvolve(Memory(slot), stop_time, State(slot), t, ARK_NORMAL);
    if (*flag == ARK_ROOT_RETURN) return StepResult::kRoot;
    if (*flag >= 0) return StepResult::kReachedStopTime;
    return StepResult::kError;
  }

  void GetRootsFound(Slot slot, int* roots) override { ERKStepGetRootInfo(Memory(slot), roots); }

  void GetStats(Slot slot, long* steps, long* rhs_evals) override {
    ERKStepGetNumSteps(Memory(slot), steps);
    ERKStepGetNumRhsEvals(Memory(slot), rhs_evals);
  }

  UniqueArkodeMemory memory_[kSlotCount];
};

}  // namespace

std::unique_ptr<StanceIntegrator> MakeArkodeStanceIntegrator(const SundialsContext& context) {
  return std::make_unique<ArkodeStanceIntegrator>(context);
}

}  // namespace hopsweep::model
