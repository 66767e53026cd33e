#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/design/design_spec.h"
#include "core/model/optimum.h"

// One design's evaluation: the per-cell optimum search of an adaptive sweep on every cell of the
// base spec, judged against the design's objective and constraints. Pure: the search's results
// come in (from this process or from the fleet), a verdict goes out.

namespace hopsweep::design {

// What a cell's optimum search gives a design, for the gait the objective picks (the optimum, or
// the cheapest self-stable gait).
struct CellOutcome {
  bool has_gait = false;          // the objective's gait exists (status ok; a stable one if asked)
  std::string reason;             // why not, when !has_gait
  double theta0_deg = 0;          // the chosen gait's touchdown angle
  double ehat_J_per_m = 0;        // its energy per metre
  double apex_eigenvalue = 0;     // its lambda (0 when stability was not computed)
  bool stability_known = false;
  double speed_m_per_s = 0;       // forward speed (x_s + x_f) / (T_s + T_f)
  std::optional<double> voltage_margin_V;  // V_max - peak voltage over the stance
  double max_voltage_V = 0;       // V_max (0: unlimited)
  bool motor_binds = false;       // theta0_opt sits on theta0,crit
  bool on_range_edge = false;     // the chosen theta0 is the [optimize] range's first or last
  int samples = 0;                // samples the search took
};

struct Evaluation {
  std::vector<double> x;          // one value per design variable, SI units
  std::vector<CellOutcome> cells; // one per cell of the base spec
  bool feasible = false;
  std::string verdict;            // "feasible", or the first constraint violated and where
  double objective_J_per_m = 0;   // the cells' mean e_hat (feasible only)
  double speed_m_per_s = 0;       // the cells' least forward speed
  double stability_margin = 0;    // the cells' least 1 - |lambda|
  std::optional<double> voltage_margin_V;  // the cells' least
  double theta0_deg = 0;          // the first cell's chosen angle (one apex height: the angle)
  double apex_eigenvalue = 0;     // the first cell's lambda
  std::vector<std::string> active_constraints;
  int samples = 0;
};

// The outcome of one cell's search for this objective.
CellOutcome OutcomeOf(const DesignSpec& spec, const model::HopperParams& params,
                      const model::OptimumResult& result);

// Applies the constraints and the objective; `x` is the design, `cells` in base-spec order.
Evaluation Judge(const DesignSpec& spec, std::vector<double> x, std::vector<CellOutcome> cells);

// The search options every evaluation of `spec` uses: exactly an adaptive sweep's worker's.
model::OptimumOptions SearchOptions(const DesignSpec& spec);

}  // namespace hopsweep::design
