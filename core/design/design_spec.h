#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/model/param_fields.h"
#include "core/spec/sweep_spec.h"

// A design spec (docs/sweep-spec.md, "Designs: [design]"): an adaptive sweep spec (theta0 =
// "optimize") whose robot is the starting design, plus a [design] table naming the robot and
// motor parameters to optimise, within bounds, for an objective and constraints. Every
// evaluation of a design is the per-cell optimum search an adaptive sweep's worker runs, on each
// cell of the base spec (several apex heights are several cells: the objective is their mean).

namespace hopsweep::design {

// One design variable: a robot or motor parameter (model::ParamFields() names it), continuous
// in [from, to], searched in log10 space when `log`.
struct DesignVariable {
  std::string name;                    // the parameter's column name: "ge", "k", "km", ...
  const model::ParamField* field = nullptr;
  double from = 0;                     // in the parameter's SI unit; from < to
  double to = 0;
  bool log = false;                    // needs from > 0
};

enum class Objective {
  kEhatOpt,        // e_hat at the cell's motor-feasible energy-optimal theta0, J/m
  kEhatOptStable,  // e_hat of the cheapest self-stable, motor-feasible gait, J/m
};

struct DesignConstraints {
  // The optimum gait (for kEhatOptStable: the stable one, always) has |lambda| < 1.
  bool self_stable = false;
  // The motor holds the gait's whole stance (V <= V_max); needs motor.vmax. With V_max set the
  // optimum search already keeps to feasible angles, so this refuses designs with no such angle.
  bool motor_feasible = true;
  // Forward speed (x_s + x_f) / (T_s + T_f) of the chosen gait, m/s; 0: none.
  double min_speed_m_per_s = 0;
  // Stability margin 1 - |lambda| of the chosen gait; -inf: none. Set by the Pareto front's
  // epsilon-constraint searches (and `min_margin`, 0 to 1).
  double min_stability_margin = -std::numeric_limits<double>::infinity();
  // The chosen theta0 must lie inside [optimize] from..to, not on its edge (where the search
  // stopped, not where e_hat is least).
  bool theta0_within_bounds = true;
};

struct SearchSettings {
  // A full-factorial scan of `scan` values per variable (evenly in the search space) first,
  // evaluated as one batch; then nlopt's bounded local search from the scan's best.
  int scan = 9;
  int max_evaluations = 200;       // scan included; the search stops at this many
  double xtol = 1e-3;              // nlopt's x tolerance in the unit box (each variable 0..1)
  // Points of each Pareto front searched for after the optimum (epsilon-constraint: the least
  // e_hat with speed, or margin, at least each of this many levels); 0: the fronts are read off
  // the evaluations the optimum's search made.
  int front_points = 0;
};

struct DesignSpec {
  spec::SweepSpec base;            // its optimize is set; its cells are what each design is averaged over
  std::vector<DesignVariable> variables;
  Objective objective = Objective::kEhatOpt;
  DesignConstraints constraints;
  SearchSettings search;
};

std::string_view Name(Objective objective);
std::optional<Objective> ParseObjective(std::string_view name);

// Parses and validates; throws spec::SpecError naming file, line, key, value and reason.
// `limits` (design_section is set here): a coordinator's own, when it checks a design it records.
DesignSpec ParseDesignSpec(const std::string& text, const std::string& source, spec::SpecLimits limits = {});
DesignSpec LoadDesignFile(const std::string& path);

// Whether the TOML text has a [design] table (false on a syntax error: the sweep parser says why).
bool HasDesignTable(const std::string& text);

// A design's id in a results database: "design-" and 16 hex digits of a hash of its spec text,
// so the same spec run again (to resume it) is the same design.
std::string DesignId(const std::string& spec_text);

// The base spec's cell `cell` with the design `x` (one value per variable, in SI units) set.
spec::Point DesignPoint(const DesignSpec& spec, std::uint64_t cell, const std::vector<double>& x);

}  // namespace hopsweep::design
