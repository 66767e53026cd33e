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
  void IntegrateEnsembleFor(const StanceConstants& constants, std::span<const StanceStart> starts,
                            std::span<const double> durations_s, double rtol,
                            std::span<StanceTrace> traces) final;

 protected:
  // One slot per StanceVariations value, in its order, with the event functions; one per
  // value without them, for IntegrateFor (root finding costs at every step even when no root
  // is wanted, and switching it off per call would free and allocate its memory); and the
  // ensemble of tangents, without events, for IntegrateEnsembleFor.
  enum class Slot {
    kPlain = 0,
    kWithSensitivity = 1,
    kWithTangent = 2,
    kPlainNoEvents = 3,
    kWithSensitivityNoEvents = 4,
    kWithTangentNoEvents = 5,
    kTangentEnsemble = 6,
  };
  static constexpr int kSlotCount = 7;
  static constexpr int kVariationsCount = 3;
  static constexpr Slot kSlots[kSlotCount] = {
      Slot::kPlain,         Slot::kWithSensitivity,         Slot::kWithTangent,
      Slot::kPlainNoEvents, Slot::kWithSensitivityNoEvents, Slot::kWithTangentNoEvents,
      Slot::kTangentEnsemble};
  enum class StepResult { kRoot, kReachedStopTime, kError };

  explicit SundialsStanceIntegrator(const SundialsContext& context);

  static bool IsEnsemble(Slot slot) { return slot == Slot::kTangentEnsemble; }
  static StanceVariations VariationsOf(Slot slot) {
    return IsEnsemble(slot) ? StanceVariations::kTangent
                            : static_cast<StanceVariations>(static_cast<int>(slot) % kVariationsCount);
  }
  static bool HasEvents(Slot slot) { return static_cast<int>(slot) < kVariationsCount; }
  // The state of one member (the whole state but for the ensemble) and of the whole vector.
  static std::size_t MemberSize(Slot slot) { return stance_callbacks::StateSize(VariationsOf(slot)); }
  static std::size_t Size(Slot slot) { return IsEnsemble(slot) ? kEnsembleSize : MemberSize(slot); }
  // What SUNDIALS calls for the slot's right-hand side and error weights.
  static int (*RhsOf(Slot slot))(double, N_Vector, N_Vector, void*) {
    return IsEnsemble(slot) ? stance_callbacks::EnsembleRhs : stance_callbacks::Rhs;
  }
  static int (*WeightsOf(Slot slot))(N_Vector, N_Vector, void*) {
    return IsEnsemble(slot) ? stance_callbacks::EnsembleErrorWeights
                            : stance_callbacks::ErrorWeights;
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
  // Sets `slot`'s tolerances and user data (data_) for one member's constants and rtol.
  void SetTolerances(Slot slot, const StanceConstants& constants, double rtol);
  // Loads the start into `slot`'s state and re-initialises its memory; returns the stop time.
  double Prepare(Slot slot, const StanceConstants& constants, const StanceStart& start,
                 double rtol, double stop_time);

  UniqueVector state_[kSlotCount];
  UniqueVector abstol_[kSlotCount];
  double last_rtol_[kSlotCount] = {-1.0, -1.0, -1.0};
  StanceConstants last_constants_[kSlotCount] = {};
  stance_callbacks::UserData data_{};
  double ensemble_scales_[kEnsembleMembers] = {};
};

}  // namespace hopsweep::model
