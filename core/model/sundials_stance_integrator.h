#pragma once

#include "core/model/stance_integrator.h"

// The event loop both SUNDIALS integrators share; subclasses supply the four library calls.
// Each keeps one integrator memory per state size (StanceVariations), created once and
// re-initialised per integration.

namespace hopsweep::model {

class SundialsStanceIntegrator : public StanceIntegrator {
 public:
  StanceTrace Integrate(const StanceConstants& constants, const StanceStart& start,
                        StanceStop stop, StanceVariations variations, double rtol) final;

 protected:
  // One slot per StanceVariations value, in its order.
  enum class Slot { kPlain = 0, kWithSensitivity = 1, kWithTangent = 2 };
  static constexpr int kSlotCount = 3;
  static constexpr Slot kSlots[kSlotCount] = {Slot::kPlain, Slot::kWithSensitivity,
                                              Slot::kWithTangent};
  enum class StepResult { kRoot, kReachedStopTime, kError };

  explicit SundialsStanceIntegrator(const SundialsContext& context);

  static std::size_t Size(Slot slot) {
    return stance_callbacks::StateSize(static_cast<StanceVariations>(slot));
  }
  N_Vector State(Slot slot) { return state_[static_cast<int>(slot)].get(); }
  N_Vector AbsTol(Slot slot) { return abstol_[static_cast<int>(slot)].get(); }

  // Re-initialise the memory of `slot` at t = 0 from State(slot), with user data (which carries
  // the tolerances: stance_callbacks::ErrorWeights) and stop time.
  virtual void Reset(Slot slot, stance_callbacks::UserData* data, double stop_time) = 0;
  virtual StepResult Advance(Slot slot, double stop_time, double* t, int* flag) = 0;
  virtual void GetRootsFound(Slot slot, int* roots) = 0;
  virtual void GetStats(Slot slot, long* steps, long* rhs_evals) = 0;

 private:
  UniqueVector state_[kSlotCount];
  UniqueVector abstol_[kSlotCount];
  double last_rtol_[kSlotCount] = {-1.0, -1.0, -1.0};
  StanceConstants last_constants_[kSlotCount] = {};
  stance_callbacks::UserData data_{};
};

}  // namespace hopsweep::model
