#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fits.h"
#include "client/analysis/least_squares.h"
#include "client/analysis/surface_fit.h"

// A correction fit of a stored sweep's optima, from typed options to a typed result: the fit and
// the fit file it would write (docs: fit file format). What `hopsweep fit` prints, the report
// shows and the dashboard serves; none of it parses flags or prints.

namespace hopsweep::analysis {

// FitModel (global | powerlaw | surface): fit_file.h.

// The solver as the fit file and the --solver flag name it: spqr | dense.
std::string_view FlagName(LeastSquaresSolver::Kind kind);
std::optional<LeastSquaresSolver::Kind> ParseSolverFlag(std::string_view name);

struct FitOptions {
  std::string sweep_id;  // recorded in the fit file
  std::string database;  // recorded in the fit file
  FitModel model = FitModel::kGlobal;
  LeastSquaresSolver::Kind solver = LeastSquaresSolver::Kind::kSuiteSparseQR;
  std::optional<double> lambda;  // surface smoothing weight >= 0; nullopt: chosen by GCV
  std::string physics;           // only cells of this physics model (slip | full); surface default: full
  FitTarget target = FitTarget::kOptimum;  // global and powerlaw; the surface fits the optimum
};

struct SurfaceFitRun {
  SurfaceFit fit;
  FitFile file;
};

// The smoothing surface over the cells of one physics model. Throws ValidationError for a
// physics model not in the sweep, UserError when the cells cannot determine a surface.
SurfaceFitRun FitSurface(const FitOptions& options, const std::vector<CellOptimum>& optima);

struct FactorFitRun {
  Fit fit;
  FitFile file;
};

// The global factor or the power law (options.model) of options.target. Throws ValidationError
// when no cell has the target, UserError when the cells cannot determine the fit.
FactorFitRun FitFactor(const FitOptions& options, const std::vector<CellOptimum>& optima);

}  // namespace hopsweep::analysis
