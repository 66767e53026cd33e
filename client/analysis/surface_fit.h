#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "client/analysis/least_squares.h"

// Correction surface: theta_num ~ c(x) * theta_an, with one factor c per node of a grid over the
// cell axes that vary (m, k, L, h) and c(x) the multilinear interpolation between nodes, so data
// may lie on or between nodes. Minimises
//     sum_i ((c(x_i) theta_an_i - theta_num_i) / theta_num_i)^2  +  lambda ||D c||^2,
// one stacked sparse least-squares system [A; sqrt(lambda) D] c = [1; 0] solved by a
// LeastSquaresSolver (SuiteSparseQR in production).
//
// D: second divided differences along each axis in the axis' coordinate normalised to [0, 1],
// each row weighted by the square root of its node spacing so ||D c||^2 approximates the sum over
// grid lines of the integral of c''^2. Second (not first) differences: the penalty leaves any
// multilinear trend unpenalised (a factor that grows linearly with h or m is not shrunk towards a
// constant), and lambda -> infinity gives the best multilinear surface rather than the global
// factor, which `fit --model global` already is.
//
// lambda is given or chosen by generalised cross-validation (by default: one lambda per two decades
// over 1e-8 .. 1e4, then at most 6 steps of Brent's minimiser in log10 lambda between the best
// one's neighbours; or over a given grid),
// GCV = n RSS / (n - tr H)^2, H = A (A^T A + lambda D^T D)^-1 A^T the data rows' hat matrix,
// over the lambdas leaving n - tr H >= 1 (near interpolation GCV is 0/0 and meaningless;
// with an estimated trace, 3 of its standard errors more). The scan solves the normal equations
// it factors anyway; the reported surface is the LeastSquaresSolver's solve at the chosen lambda.
// tr H and diag H are exact (dense inverse of the normal matrix) up to exact_trace_max_nodes
// nodes (500: a 500^3 dense inverse per lambda is ~0.1 s); above, tr H is a seeded Hutchinson
// estimate (Rademacher probes, one sparse CHOLMOD factor of A^T A + lambda D^T D per lambda) and
// the leave-one-out error falls back to GCV's approximation e_i / (1 - tr H / n) (loo_exact =
// false). Exact LOO for a linear smoother: e_i / (1 - H_ii), H_ii = a_i^T G^-1 a_i.

namespace hopsweep::analysis {

// Axes a surface can have, in this order; names as in the sweep's columns: the robot (m, k, L,
// apex height h) and its motor (torque constant km, transmission ge, resistance r).
inline constexpr std::size_t kSurfaceAxes = 7;
inline constexpr std::array<const char*, kSurfaceAxes> kSurfaceAxisNames = {"m", "k", "L", "h", "km", "ge", "r"};
using SurfaceCoordinates = std::array<double, kSurfaceAxes>;

struct SurfacePoint {
  SurfaceCoordinates x;  // m kg, k N/m, L m, h m (apex, not h_d), km N m/A, ge rad/m, r ohm
  double theta_num_rad;     // numeric optimum, > 0
  double theta_an_rad;      // prefactor-free (m g h_d / (k L^2))^(1/4), > 0
};

struct SurfaceAxis {
  std::string name;           // one of kSurfaceAxisNames
  int index = 0;              // into SurfacePoint::x
  std::vector<double> nodes;  // strictly increasing, at least 2
};

struct CorrectionSurface {
  std::vector<SurfaceAxis> axes;   // the axes that vary; none: one global factor
  std::vector<double> correction;  // one factor per node, row-major, last axis fastest
};

// c(x) by multilinear interpolation; x is indexed like SurfacePoint::x. A coordinate outside its
// axis' node range throws model::ValidationError naming the axis, the value and the range.
double Evaluate(const CorrectionSurface& surface, const SurfaceCoordinates& x);

struct SurfaceFitOptions {
  std::optional<double> lambda;     // given (>= 0); empty: GCV over lambda_grid
  std::vector<double> lambda_grid;  // empty: coarse grid 10^-8, 10^-6, ..., 10^4, then Brent
  // Nodes per axis (by SurfacePoint index); empty: the distinct values of the data (an axis
  // whose values agree to 1e-12 relative is constant, dropped and reported).
  std::array<std::vector<double>, kSurfaceAxes> nodes;
  long exact_trace_max_nodes = 500;  // above: Hutchinson estimate of tr H
  int hutchinson_probes = 32;        // relative std of tr H <= sqrt(2 / (probes tr H))
  unsigned seed = 4;                 // of the Rademacher probes
};

struct SurfaceFit {
  CorrectionSurface surface;
  std::vector<std::string> dropped;   // constant axes, "L: constant 0.5 in the data"
  std::vector<double> residuals;      // (c(x_i) theta_an_i - theta_num_i) / theta_num_i
  std::vector<double> loo_residuals;  // leave-one-out, same sign convention
  double lambda = 0;
  bool lambda_from_gcv = false;
  std::vector<std::array<double, 2>> gcv_curve;  // (lambda, GCV) for each lambda tried, by lambda
  double gcv_score = 0;
  double effective_dof = 0;  // tr H
  bool trace_exact = true;
  bool loo_exact = true;
  long observations = 0;
  double rms_relative_residual = 0;
  double max_abs_relative_residual = 0;
  double loo_rms_relative = 0;
};

// Throws FitError for an empty, underdetermined or rank-deficient problem, or data outside
// given nodes; model::ValidationError for a negative lambda.
SurfaceFit FitCorrectionSurface(std::span<const SurfacePoint> points, LeastSquaresSolver& solver,
                                const SurfaceFitOptions& options = {});

// The pieces of the system, for benchmarks and tests: data rows A (n x nodes, row i holds the
// interpolation weights of x_i times theta_an_i / theta_num_i; right-hand side all ones) and the
// penalty D.
struct SurfaceDesign {
  SparseMatrix data;
  SparseMatrix penalty;
};
SurfaceDesign BuildSurfaceDesign(std::span<const SurfacePoint> points, const std::vector<SurfaceAxis>& axes);

// [A; sqrt(lambda) D] and its right-hand side [1; 0].
SparseMatrix StackedSystem(const SurfaceDesign& design, double lambda);
Eigen::VectorXd StackedRhs(const SurfaceDesign& design);

}  // namespace hopsweep::analysis
