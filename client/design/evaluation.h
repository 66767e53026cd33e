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

// One sample a cell's search took, as it is stored: its angle, status and outputs in
// model::SampleFields() order (NaN where none). The same form in this process and from a database,
// so a design judged from either is judged alike.
struct SearchSample {
  double theta0_deg = 0;
  model::SampleStatus status = model::SampleStatus::kIntegratorFailed;
  std::vector<double> values;
};

// What the search itself concluded (table `searches`, or model::OptimumResult).
struct SearchSummary {
  model::OptimumStatus status = model::OptimumStatus::kNoGait;
  bool motor_constraint_active = false;
  bool on_scan_edge = false;
};

SearchSample ToSearchSample(double theta0_rad, const model::Sample& sample);

// The outcome of one cell's search for this objective. `samples` in the order taken; when the
// search succeeded its optimum is the last (the search evaluates it last, as a worker stores it).
// ehat_opt_stable picks the cheapest self-stable sample the motor holds (status ok): the stable
// search evaluates the cheapest stable gait, so it is among them.
CellOutcome OutcomeOf(const DesignSpec& spec, const model::HopperParams& params, const SearchSummary& summary,
                      const std::vector<SearchSample>& samples);

// Applies the constraints and the objective; `x` is the design, `cells` in base-spec order.
Evaluation Judge(const DesignSpec& spec, std::vector<double> x, std::vector<CellOutcome> cells);

// The search options every evaluation of `spec` uses: exactly an adaptive sweep's worker's.
model::OptimumOptions SearchOptions(const DesignSpec& spec);

}  // namespace hopsweep::design
