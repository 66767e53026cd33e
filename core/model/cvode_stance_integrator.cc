#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "core/model/sundials_stance_integrator.h"

// CVODE with the variable-order Adams-Moulton method and fixed-point iteration: the stance ODE
// is smooth and non-stiff at these stiffnesses, so no Jacobian or linear solver is needed.

namespace hopsweep::model {
namespace {

struct CvodeMemoryDeleter {
  void operator()(void* memory) const { CVodeFree(&memory); }
};
using UniqueCvodeMemory = std::unique_ptr<void, CvodeMemoryDeleter>;

// CVODE needs a step budget; a half stance at rtol 1e-14 takes well under a thousand steps.
constexpr long kMaxSteps = 20000;

class CvodeStanceIntegrator final : public SundialsStanceIntegrator {
 public:
  explicit CvodeStanceIntegrator(const SundialsContext& context)
      : SundialsStanceIntegrator(context) {
    for (Slot slot : kSlots) {
      const int i = static_cast<int>(slot);
      void* memory = CVodeCreate(CV_ADAMS, context.get());
      CheckSetup(memory, "CVodeCreate");
      memory_[i].reset(memory);
      CheckSetup(CVodeInit(memory, RhsOf(slot), 0.0, State(slot)), "CVodeInit");
      CheckSetup(CVodeWFtolerances(memory, WeightsOf(slot)), "CVodeWFtolerances");
      SUNNonlinearSolver solver = SUNNonlinSol_FixedPoint(State(slot), 0, context.get());
      CheckSetup(solver, "SUNNonlinSol_FixedPoint");
      solver_[i].reset(solver);
      CheckSetup(CVodeSetNonlinearSolver(memory, solver), "CVodeSetNonlinearSolver");
      if (HasEvents(slot)) {
        CheckSetup(CVodeRootInit(memory, stance_callbacks::kRootCount, stance_callbacks::Roots),
                   "CVodeRootInit");
        int directions[stance_callbacks::kRootCount];
        std::copy(std::begin(stance_callbacks::kRootDirections),
                  std::end(stance_callbacks::kRootDirections), directions);
        CheckSetup(CVodeSetRootDirection(memory, directions), "CVodeSetRootDirection");
        CheckSetup(CVodeSetNoInactiveRootWarn(memory), "CVodeSetNoInactiveRootWarn");
      }
      CheckSetup(CVodeSetMaxNumSteps(memory, kMaxSteps), "CVodeSetMaxNumSteps");
      CheckSetup(CVodeSetErrHandlerFn(memory, stance_callbacks::SilenceErrors, nullptr),
                 "CVodeSetErrHandlerFn");
    }
  }

 private:
  void* Memory(Slot slot) { return memory_[static_cast<int>(slot)].get(); }

  void Reset(Slot slot, stance_callbacks::UserData* data, double stop_time) override {
    void* memory = Memory(slot);
    CheckSetup(CVodeReInit(memory, 0.0, State(slot)), "CVodeReInit");
    CheckSetup(CVodeSetUserData(memory, data), "CVodeSetUserData");
    CheckSetup(CVodeSetStopTime(memory, stop_time), "CVodeSetStopTime");
  }

  StepResult Advance(Slot slot, double stop_time, double* t, int* flag) override {
    *flag = CVode(Memory(slot), stop_time, State(slot), t, CV_NORMAL);
    if (*flag == CV_ROOT_RETURN) return StepResult::kRoot;
    if (*flag >= 0) return StepResult::kReachedStopTime;
    return StepResult::kError;
  }

  void GetRootsFound(Slot slot, int* roots) override { CVodeGetRootInfo(Memory(slot), roots); }

  void GetStats(Slot slot, long* steps, long* rhs_evals) override {
    CVodeGetNumSteps(Memory(slot), steps);
    CVodeGetNumRhsEvals(Memory(slot), rhs_evals);
  }

  UniqueCvodeMemory memory_[kSlotCount];
  UniqueNonlinearSolver solver_[kSlotCount];
};

}  // namespace

std::unique_ptr<StanceIntegrator> MakeCvodeStanceIntegrator(const SundialsContext& context) {
  return std::make_unique<CvodeStanceIntegrator>(context);
}

}  // namespace hopsweep::model
