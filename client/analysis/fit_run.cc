#include "client/analysis/fit_run.h"

#include <set>

#include "core/model/enum_names.h"

#include "core/model/units.h"
#include "core/model/user_error.h"
#include "core/model/validation_error.h"

namespace hopsweep::analysis {
namespace {

std::vector<CellOptimum> OfPhysics(std::vector<CellOptimum> optima, const std::string& physics) {
  if (physics.empty()) return optima;
  std::erase_if(optima, [&](const CellOptimum& o) { return ModelName(o) != physics; });
  if (optima.empty()) throw model::ValidationError("physics", physics, "a physics model of this sweep (slip|full)");
  return optima;
}

// The surface is fitted per physics model: the one given, else 'full' when present, else the only one.
std::string SurfacePhysics(const std::vector<CellOptimum>& optima, const std::string& given) {
  std::set<std::string> models;
  for (const auto& o : optima) models.insert(ModelName(o));
  std::string all;
  for (const auto& m : models) all += (all.empty() ? "" : "|") + m;
  if (!given.empty()) {
    if (!models.count(given)) throw model::ValidationError("physics", given, "one of " + all + " (models in this sweep)");
    return given;
  }
  if (models.count("full")) return "full";
  if (models.size() == 1) return *models.begin();
  throw UserError("this sweep has physics models " + all + ": choose one with --physics");
}

// theta_num_deg: the fitted target's angle in the cell (the optimum unless the target says).
FitResidual Residual(const CellOptimum& o, double theta_num_deg, double theta_fit_rad) {
  const double num = theta_num_deg * model::kDegToRad;
  const model::RobotParams& r = o.params.robot;
  return {o.params.model.kind, r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m, theta_num_deg,
          theta_fit_rad / model::kDegToRad, (num - theta_fit_rad) / num};
}

FitFile FileOf(const FitOptions& options, long cells) {
  FitFile file;
  file.fit = options.model;
  file.sweep_id = options.sweep_id;
  file.database = options.database;
  file.solver = std::string(FlagName(options.solver));
  file.cells = cells;
  return file;
}

// The solvers' names on the command line (--solver) and in fit files, shorter than their Name.
constexpr model::EnumNames<LeastSquaresSolver::Kind, 2> kSolverFlags = {{
    {LeastSquaresSolver::Kind::kSuiteSparseQR, "spqr"},
    {LeastSquaresSolver::Kind::kDenseQR, "dense"},
}};

}  // namespace

std::string_view FlagName(LeastSquaresSolver::Kind kind) { return model::NameIn(kSolverFlags, kind); }
std::optional<LeastSquaresSolver::Kind> ParseSolverFlag(std::string_view name) {
  return model::ParseIn(kSolverFlags, name);
}

SurfaceFitRun FitSurface(const FitOptions& options, const std::vector<CellOptimum>& all) {
  const std::string physics = SurfacePhysics(all, options.physics);
  std::vector<SurfacePoint> points;
  std::vector<const CellOptimum*> used;
  for (const auto& o : all) {
    const auto an = ModelName(o) == physics ? PrefactorFree(o) : std::nullopt;
    if (!an) continue;
    const model::RobotParams& r = o.params.robot;
    const model::MotorParams& motor = o.params.motor;
    points.push_back({{r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m, motor.torque_constant_Nm_per_A,
                       motor.transmission_rad_per_m, motor.resistance_ohm},
                      o.theta0_opt_deg * model::kDegToRad, *an});
    used.push_back(&o);
  }
  SurfaceFitOptions surface_options;
  surface_options.lambda = options.lambda;
  auto solver = LeastSquaresSolver::Create(options.solver);
  SurfaceFitRun run;
  SurfaceFit& fit = run.fit;
  try {
    fit = FitCorrectionSurface(points, *solver, surface_options);
  } catch (const FitError& e) {
    throw UserError(std::string("cannot fit surface: ") + e.what());
  }
  FitOptions surface = options;
  surface.model = FitModel::kSurface;
  run.file = FileOf(surface, fit.observations);
  FitFile& file = run.file;
  file.dropped_terms = fit.dropped;
  file.surface = FitFileSurface{fit.surface, physics, fit.lambda, fit.lambda_from_gcv ? "gcv" : "given",
                                fit.gcv_score, fit.effective_dof, fit.loo_rms_relative};
  for (std::size_t i = 0; i < used.size(); ++i) {
    file.residuals.push_back(Residual(*used[i], used[i]->theta0_opt_deg, (1.0 + fit.residuals[i]) * points[i].theta_num_rad));
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  return run;
}

FactorFitRun FitFactor(const FitOptions& options, const std::vector<CellOptimum>& all) {
  const auto optima = OfPhysics(all, options.physics);
  const FitTarget target = options.target;
  const auto points = FitPointsOf(optima, target);
  const std::string target_name(Name(target));
  if (points.empty() && target == FitTarget::kStableFrom) {
    throw model::ValidationError("target", target_name,
                                 "opt or opt_stable: no cell of sweep " + options.sweep_id +
                                     " has a stability boundary in its grid (|lambda| never crosses 1 there, or stability is off)");
  }
  if (points.empty() && target == FitTarget::kOptStable) {
    throw model::ValidationError("target", target_name,
                                 "opt: no cell of sweep " + options.sweep_id +
                                     " has a self-stable gait in its grid the fit can use (stability off, none stable, or h <= L)");
  }
  auto solver = LeastSquaresSolver::Create(options.solver);
  FactorFitRun run;
  Fit& fit = run.fit;
  try {
    if (options.model == FitModel::kGlobal) fit = FitGlobalFactor(points, *solver);
    else fit = FitPowerLaw(points, *solver);
  } catch (const FitError& e) {
    throw UserError(std::string("cannot fit ") + std::string(Name(options.model)) + ": " + e.what());
  }
  run.file = FileOf(options, fit.observations);
  FitFile& file = run.file;
  for (std::size_t j = 0; j < fit.names.size(); ++j) file.coefficients.push_back({fit.names[j], fit.values[j], fit.stderrs[j]});
  file.dropped_terms = fit.dropped;
  // points holds, in order, the cells TargetDeg accepts: the fitted ones, motor terms included.
  std::size_t fitted = 0;
  for (const auto& o : optima) {
    if (const auto num = TargetDeg(o, target)) {
      file.residuals.push_back(Residual(o, *num, Predict(fit, points[fitted++])));
    }
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  return run;
}

}  // namespace hopsweep::analysis
