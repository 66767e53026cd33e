#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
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
  // The cell's stored grid points of every status: fewer than its theta0 axis while a running
  // sweep's line is partly stored (its optimum is then provisional).
  int stored_points = 0;
  // Self-stability along the cell's grid (docs/model.md §10), from the stored apex eigenvalues;
  // none when no stored sample of the cell has one (stability off), when no grid point is
  // self-stable, and for adaptive cells (their searches store no stable set).
  std::optional<double> theta0_stable_from_deg;  // where |lambda| falls through 1 first
  bool stable_boundary = false;  // theta0_stable_from_deg is a crossing, not the grid's first point
  std::optional<double> theta0_opt_stable_deg;   // cheapest self-stable grid point
  std::optional<double> ehat_opt_stable;         // J/m, e_hat there
  std::optional<double> stable_premium_pct;      // 100 (ehat_opt_stable / ehat_min - 1)
};

// One stored grid point as the stable quantities need it.
struct StabilityPoint {
  double theta_deg = 0;
  double ehat = 0;            // J/m; meaningful with a gait
  bool usable = false;        // a gait, and motor-feasible when the cell has a V_max
  double eigenvalue = 0;      // lambda; NaN when not computed (no gait, or stability off)
};

// Fills o's stable quantities from the cell's grid points (any order). Leaves them empty when
// no point carries an eigenvalue or none is self-stable.
void SetGridStability(std::vector<StabilityPoint> points, CellOptimum& o);

// The physics model's name, "slip" or "full".
std::string ModelName(const CellOptimum& optimum);

// The paper's prefactor-free theta0 (rad) for a cell: none when h <= L (the formulas do not
// apply) or when the motor holds the optimum at theta0,crit (they predict e_hat's own minimum).
std::optional<double> PrefactorFree(const CellOptimum& optimum);

// Which angle of a cell the correction fits model: the optimum, the stability boundary
// (theta0_stable_from_deg where it is a crossing) or the cheapest self-stable gait.
enum class FitTarget { kOptimum, kStableFrom, kOptStable };
std::string_view Name(FitTarget target);  // opt | stable_from | opt_stable
std::optional<FitTarget> ParseFitTarget(std::string_view name);

// The target's angle in a cell, deg, when the cell takes part in its fit: the optimum where
// PrefactorFree applies; the boundary where it is a located crossing and h > L; the cheapest
// stable gait where PrefactorFree applies and there is one.
std::optional<double> TargetDeg(const CellOptimum& optimum, FitTarget target);

// The cells the correction fits use, with their motors: every cell TargetDeg gives an angle,
// in order, theta_num that angle.
std::vector<FitPoint> FitPointsOf(const std::vector<CellOptimum>& optima, FitTarget target = FitTarget::kOptimum);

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
