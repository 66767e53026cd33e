#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "client/design/evaluation.h"

// The search over a design space: a full-factorial scan of the unit box (each variable 0..1,
// log-scaled where asked), evaluated as one batch, then nlopt's Subplex (LN_SBPLX, a bounded
// derivative-free local method that tolerates the infeasible designs' +inf) from the scan's
// best feasible design, inside the scan cells around it; with [design] front_points, more local
// searches for the Pareto fronts (epsilon-constraint: least e_hat with the speed, or the
// stability margin, at least each of front_points levels). Deterministic: no random start, so a
// run repeated (after a crash, with a cache of evaluations) asks for the same designs in the
// same order. Every distinct design is evaluated once (designs are compared bit for bit).

namespace hopsweep::design {

// Evaluates a batch of designs (each one value per variable, SI units), in order.
using BatchEvaluator = std::function<std::vector<Evaluation>(const std::vector<std::vector<double>>&)>;

struct DesignRun {
  std::vector<Evaluation> evaluations;  // distinct designs, in the order first asked for
  // The least feasible objective after each evaluation (NaN until one is feasible): the
  // convergence curve.
  std::vector<double> best_so_far;
  std::optional<std::size_t> best;      // index into evaluations; none when none is feasible
  std::size_t scan_evaluations = 0;
  std::size_t optimum_evaluations = 0;  // evaluations until the optimum's search ended (scan included)
  std::string stop;                     // why the search ended, in words
  // Non-dominated feasible designs (indices, by ascending objective): least e_hat against
  // greatest forward speed, and against greatest stability margin 1 - |lambda|.
  std::vector<std::size_t> pareto_speed;
  std::vector<std::size_t> pareto_stability;
};

DesignRun SearchDesign(const DesignSpec& spec, const BatchEvaluator& evaluate);

// A point of the unit box as a design (SI units) and back.
std::vector<double> FromUnit(const DesignSpec& spec, const std::vector<double>& u);

// The indices of `evaluations` not dominated in (objective down, score(e) up), feasible only.
std::vector<std::size_t> ParetoFront(const std::vector<Evaluation>& evaluations,
                                     double (*score)(const Evaluation&));

}  // namespace hopsweep::design
