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
  StanceTrace IntegrateFor(const StanceConstants& constants, const StanceStart& start,
                           double duration_s, StanceVariations variations, double rtol) final;

 protected:
  // One slot per StanceVariations value, in its order, with the event functions; and one per
  // value without them, for IntegrateFor (root finding costs at every step even when no root
  // is wanted, and switching it off per call would free and allocate its memory).
  enum class Slot {
    kPlain = 0,
    kWithSensitivity = 1,
    kWithTangent = 2,
    kPlainNoEvents = 3,
    kWithSensitivityNoEvents = 4,
    kWithTangentNoEvents = 5,
  };
  static constexpr int kSlotCount = 6;
  static constexpr int kVariationsCount = 3;
  static constexpr Slot kSlots[kSlotCount] = {
      Slot::kPlain,         Slot::kWithSensitivity,         Slot::kWithTangent,
      Slot::kPlainNoEvents, Slot::kWithSensitivityNoEvents, Slot::kWithTangentNoEvents};
  enum class StepResult { kRoot, kReachedStopTime, kError };

  explicit SundialsStanceIntegrator(const SundialsContext& context);

  static StanceVariations VariationsOf(Slot slot) {
    return static_cast<StanceVariations>(static_cast<int>(slot) % kVariationsCount);
  }
  static bool HasEvents(Slot slot) { return static_cast<int>(slot) < kVariationsCount; }
  static std::size_t Size(Slot slot) { return stance_callbacks::StateSize(VariationsOf(slot)); }
  N_Vector State(Slot slot) { return state_[static_cast<int>(slot)].get(); }
  N_Vector AbsTol(Slot slot) { return abstol_[static_cast<int>(slot)].get(); }

  // Re-initialise the memory of `slot` at t = 0 from State(slot), with user data (which carries
  // the tolerances: stance_callbacks::ErrorWeights) and stop time.
  virtual void Reset(Slot slot, stance_callbacks::UserData* data, double stop_time) = 0;
  virtual StepResult Advance(Slot slot, double stop_time, double* t, int* flag) = 0;
  virtual void GetRootsFound(Slot slot, int* roots) = 0;
  virtual void GetStats(Slot slot, long* steps, long* rhs_evals) = 0;

 private:
  // Loads the start into `slot`'s state and re-initialises its memory; returns the stop time.
  double Prepare(Slot slot, const StanceConstants& constants, const StanceStart& start,
                 double rtol, double stop_time);

  UniqueVector state_[kSlotCount];
  UniqueVector abstol_[kSlotCount];
  double last_rtol_[kSlotCount] = {-1.0, -1.0, -1.0};
  StanceConstants last_constants_[kSlotCount] = {};
  stance_callbacks::UserData data_{};
};

}  // namespace hopsweep::model
