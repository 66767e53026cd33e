#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "client/analysis/cell_columns.h"
#include "client/analysis/fits.h"
#include "core/model/params.h"
#include "core/store/results_store.h"

// Optimum of each cell (all parameters but theta0) of a stored theta0-grid sweep: the best grid
// point, refined by the parabola through it and its two neighbours. With a voltage limit only
// motor-feasible points (whole-stance test) count, as in the paper's Fig. 6.

namespace hopsweep::analysis {

struct CellOptimum : CellParams {  // params and apex_height_m: the cell
  std::int64_t cell_id = 0;     // cells.id in the results database
  std::uint64_t cell_key = 0;   // spec::CellHash of the cell's parameters
  double theta0_grid_deg = 0;   // best grid point
  double theta0_opt_deg = 0;    // refined
  double ehat_min = 0;          // J/m, at the refined point (parabola's minimum value)
  double error_bound_deg = 0;   // |refined - grid best|, or half a grid step on an edge
  bool on_edge = false;         // best point is the first or last feasible grid point
  bool motor_limited = false;   // infeasible points were excluded
  bool constraint_active = false;  // the motor binds: the optimum is theta0,crit, not e_hat's minimum
  bool adaptive = false;        // found by a search (theta0 = "optimize"), not on a grid
  int points = 0;               // grid points with a usable gait, or samples the search took
};

// The physics model's name, "slip" or "full".
std::string ModelName(const CellOptimum& optimum);

// The paper's prefactor-free theta0 (rad) for a cell: none when h <= L (the formulas do not
// apply) or when the motor holds the optimum at theta0,crit (they predict e_hat's own minimum).
std::optional<double> PrefactorFree(const CellOptimum& optimum);

// The cells the correction fits use, with their motors: every cell PrefactorFree applies to.
std::vector<FitPoint> FitPointsOf(const std::vector<CellOptimum>& optima);

// The vertex (x, y) of the parabola through three points, x0 < x1 < x2; none unless convex.
std::optional<std::pair<double, double>> ParabolaMinimum(double x0, double y0, double x1, double y1,
                                                         double x2, double y2);

// Which constraint holds the optimum where it is: "none", "motor" (theta0,crit, Fig. 6), or
// "range" (the minimum sits on the scanned range's edge).
std::string ActiveConstraint(const CellOptimum& optimum);

// Reads every stored point of the sweep and returns one optimum per cell with a gait, in
// ListingKey order. For an adaptive sweep (theta0 = "optimize") each cell's stored point is its
// search's optimum; the error bound is then twice the search tolerance (a tenth of it on
// theta0,crit).
std::vector<CellOptimum> CellOptima(store::ResultsStore& store, const std::string& sweep_id);

}  // namespace hopsweep::analysis
