#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fits.h"
#include "client/analysis/surface_fit.h"
#include "client/cli/command_error.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/stored_sweep.h"
#include "client/output/number_text.h"
#include "client/output/result_printer.h"
#include "core/store/results_store.h"
#include "core/model/analytic.h"
#include "core/model/units.h"
#include "core/model/validation_error.h"

// hopsweep fit: correction-factor fits of a stored sweep's optima (global factor, power law,
// smoothing surface), printed and optionally written as a fit file.

namespace hopsweep::client {
namespace {

using nlohmann::ordered_json;

using analysis::PrefactorFree;

analysis::LeastSquaresSolver::Kind SolverKind(const std::string& name) {
  if (name == "spqr") return analysis::LeastSquaresSolver::Kind::kSuiteSparseQR;
  if (name == "dense") return analysis::LeastSquaresSolver::Kind::kDenseQR;
  throw model::ValidationError("solver", name, "one of spqr|dense");
}

}  // namespace

namespace {

std::vector<analysis::CellOptimum> OfPhysics(std::vector<analysis::CellOptimum> optima, const std::string& physics) {
  if (physics.empty()) return optima;
  std::erase_if(optima, [&](const analysis::CellOptimum& o) { return analysis::ModelName(o) != physics; });
  if (optima.empty()) throw model::ValidationError("physics", physics, "a physics model of this sweep (slip|full)");
  return optima;
}

// The surface is fitted per physics model: --physics, else 'full' when present, else the only one.
std::string SurfacePhysics(const std::vector<analysis::CellOptimum>& optima, const std::string& given) {
  std::set<std::string> models;
  for (const auto& o : optima) models.insert(analysis::ModelName(o));
  std::string all;
  for (const auto& m : models) all += (all.empty() ? "" : "|") + m;
  if (!given.empty()) {
    if (!models.count(given)) throw model::ValidationError("physics", given, "one of " + all + " (models in this sweep)");
    return given;
  }
  if (models.count("full")) return "full";
  if (models.size() == 1) return *models.begin();
  throw CommandError("this sweep has physics models " + all + ": choose one with --physics");
}

std::optional<double> ParseLambda(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v >= 0) || !std::isfinite(v)) throw model::ValidationError("lambda", text, "a number >= 0");
  return v;
}

// theta_num_deg: the fitted target's angle in the cell (the optimum unless --target says).
analysis::FitResidual Residual(const analysis::CellOptimum& o, double theta_num_deg, double theta_fit_rad) {
  const double num = theta_num_deg * model::kDegToRad;
  const model::RobotParams& r = o.params.robot;
  return {analysis::ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m, theta_num_deg,
          theta_fit_rad / model::kDegToRad, (num - theta_fit_rad) / num};
}

analysis::FitTarget Target(const AnalysisCommand& c) {
  const std::optional<analysis::FitTarget> target = analysis::ParseFitTarget(c.target);
  if (!target) throw model::ValidationError("target", c.target, "one of opt|stable_from|opt_stable");
  return *target;
}

// What a target's rows say in the printed fit.
const char* TargetLabel(analysis::FitTarget target) {
  switch (target) {
    case analysis::FitTarget::kOptimum: return "theta0,opt";
    case analysis::FitTarget::kStableFrom: return "theta0,stable_from";
    case analysis::FitTarget::kOptStable: return "theta0,opt,stable";
  }
  return "?";
}

void WriteFitOut(const AnalysisCommand& c, const analysis::FitFile& file) {
  if (!c.out.empty()) analysis::WriteFitFile(c.out, file);
}

std::string Short(double v) { return NumberText("%.4g", v); }

// Node table: a 2-D grid for one or two axes, else the first rows of the node list.
void PrintNodes(const analysis::CorrectionSurface& s, std::ostream& out) {
  const auto& axes = s.axes;
  if (axes.empty()) {
    out << "  one node (every axis constant): c = " << Short(s.correction[0]) << "\n";
    return;
  }
  if (axes.size() <= 2) {
    const auto& cols = axes.back().nodes;
    const std::size_t rows = axes.size() == 2 ? axes[0].nodes.size() : 1;
    out << "  " << (axes.size() == 2 ? axes[0].name + " \\ " + axes[1].name : axes[0].name);
    for (double v : cols) out << "\t" << Short(v);
    out << "\n";
    for (std::size_t r = 0; r < rows; ++r) {
      out << "  " << (axes.size() == 2 ? Short(axes[0].nodes[r]) : "c");
      for (std::size_t q = 0; q < cols.size(); ++q) out << "\t" << Short(s.correction[r * cols.size() + q]);
      out << "\n";
    }
    return;
  }
  constexpr std::size_t kShownNodes = 12;
  out << "  node";
  for (const auto& a : axes) out << "\t" << a.name;
  out << "\tc\n";
  for (std::size_t i = 0; i < std::min(kShownNodes, s.correction.size()); ++i) {
    out << "  " << i;
    std::size_t rest = i;
    std::vector<double> x(axes.size());
    for (std::size_t a = axes.size(); a-- > 0;) {
      x[a] = axes[a].nodes[rest % axes[a].nodes.size()];
      rest /= axes[a].nodes.size();
    }
    for (double v : x) out << "\t" << Short(v);
    out << "\t" << Short(s.correction[i]) << "\n";
  }
  const auto [lo, hi] = std::minmax_element(s.correction.begin(), s.correction.end());
  out << "  ... " << s.correction.size() << " nodes, c in [" << Short(*lo) << ", " << Short(*hi)
      << "]; all of them with --json or --out\n";
}

}  // namespace

SurfaceFitRun FitSurface(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& all) {
  const std::string physics = SurfacePhysics(all, c.physics);
  std::vector<analysis::SurfacePoint> points;
  std::vector<const analysis::CellOptimum*> used;
  for (const auto& o : all) {
    const auto an = analysis::ModelName(o) == physics ? PrefactorFree(o) : std::nullopt;
    if (!an) continue;
    const model::RobotParams& r = o.params.robot;
    const model::MotorParams& motor = o.params.motor;
    points.push_back({{r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m, motor.torque_constant_Nm_per_A,
                       motor.transmission_rad_per_m, motor.resistance_ohm},
                      o.theta0_opt_deg * model::kDegToRad, *an});
    used.push_back(&o);
  }
  analysis::SurfaceFitOptions options;
  options.lambda = ParseLambda(c.lambda);
  auto solver = analysis::LeastSquaresSolver::Create(SolverKind(c.solver));
  SurfaceFitRun run;
  analysis::SurfaceFit& fit = run.fit;
  try {
    fit = analysis::FitCorrectionSurface(points, *solver, options);
  } catch (const analysis::FitError& e) {
    throw CommandError(std::string("cannot fit surface: ") + e.what());
  }
  analysis::FitFile& file = run.file;
  file.fit = "surface";
  file.sweep_id = c.sweep_id;
  file.database = c.db;
  file.solver = c.solver;
  file.cells = fit.observations;
  file.dropped_terms = fit.dropped;
  file.surface = analysis::FitFileSurface{fit.surface, physics, fit.lambda, fit.lambda_from_gcv ? "gcv" : "given",
                                          fit.gcv_score, fit.effective_dof, fit.loo_rms_relative};
  for (std::size_t i = 0; i < used.size(); ++i) {
    file.residuals.push_back(Residual(*used[i], used[i]->theta0_opt_deg, (1.0 + fit.residuals[i]) * points[i].theta_num_rad));
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  return run;
}

namespace {

void PrintSurfaceFit(const AnalysisCommand& c, const SurfaceFitRun& run, std::ostream& out) {
  const analysis::SurfaceFit& fit = run.fit;
  if (c.json) {
    ordered_json json = analysis::ToJson(run.file);
    json["model"] = "surface";
    json["trace_exact"] = fit.trace_exact;
    json["loo_exact"] = fit.loo_exact;
    out << json.dump() << "\n";
    return;
  }
  char line[256];
  out << "fit surface over " << fit.observations << " cells of physics model " << run.file.surface->physics_model
      << " (" << analysis::Name(SolverKind(c.solver)) << ")\n  axes:";
  for (const auto& a : fit.surface.axes) {
    out << " " << a.name << " (" << a.nodes.size() << " nodes, " << Short(a.nodes.front()) << ".." << Short(a.nodes.back()) << ")";
  }
  out << (fit.surface.axes.empty() ? " none" : "") << "\n";
  for (const std::string& d : fit.dropped) out << "  not fitted: " << d << "\n";
  if (fit.lambda_from_gcv) {
    std::snprintf(line, sizeof line, "  lambda = %.3g, chosen by GCV, %zu lambda values tried in [%.0e, %.0e] with n - tr H >= 1 (GCV %.3g)\n", fit.lambda,
                  fit.gcv_curve.size(), fit.gcv_curve.front()[0], fit.gcv_curve.back()[0], fit.gcv_score);
  } else {
    std::snprintf(line, sizeof line, "  lambda = %.3g, given (GCV %.3g)\n", fit.lambda, fit.gcv_score);
  }
  out << line;
  std::snprintf(line, sizeof line, "  effective dof = %.3g of %zu nodes (%s)\n", fit.effective_dof, fit.surface.correction.size(),
                fit.trace_exact ? "exact tr H" : "Hutchinson estimate of tr H");
  out << line;
  std::snprintf(line, sizeof line, "  relative residual of theta0,opt: rms %.3g %%, max %.3g %%; leave-one-out rms %.3g %% (%s)\n",
                100 * fit.rms_relative_residual, 100 * fit.max_abs_relative_residual, 100 * fit.loo_rms_relative,
                fit.loo_exact ? "exact" : "GCV approximation");
  out << line;
  PrintNodes(fit.surface, out);
}

// The fit's options that need no data: the solver it names, or the error for a bad one.
analysis::LeastSquaresSolver::Kind CheckedFitSolver(const AnalysisCommand& c) {
  if (c.fit_model != "global" && c.fit_model != "powerlaw" && c.fit_model != "surface") {
    throw model::ValidationError("model", c.fit_model, "one of global|powerlaw|surface");
  }
  const analysis::LeastSquaresSolver::Kind solver_kind = SolverKind(c.solver);
  if (!c.lambda.empty() && c.fit_model != "surface") throw CommandError("--lambda applies to --model surface only");
  const analysis::FitTarget target = Target(c);
  if (target != analysis::FitTarget::kOptimum && c.fit_model == "surface") {
    throw model::ValidationError("target", c.target, "opt with --model surface (global and powerlaw fit the stable targets)");
  }
  // A fit file is read as a fit of theta0,opt (predict, plot, report): it holds that target only.
  if (target != analysis::FitTarget::kOptimum && !c.out.empty()) {
    throw model::ValidationError("target", c.target, "opt with --out (fit files hold fits of theta0,opt)");
  }
  return solver_kind;
}

}  // namespace

Registered AddFit(CLI::App& sub) {
  auto c = std::make_shared<AnalysisCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--model", c->fit_model, "global | powerlaw | surface (default global)");
  sub.add_option("--solver", c->solver, "spqr | dense (default spqr, SuiteSparseQR)");
  sub.add_option("--lambda", c->lambda, "surface smoothing weight >= 0 (default: chosen by GCV)");
  sub.add_option("--target", c->target, "opt | stable_from | opt_stable: the angle fitted (default opt, the optimum)");
  sub.add_option("--physics", c->physics, "only cells of this model, slip | full (surface default: full)");
  sub.add_option("--out", c->out, "also write the fit file here (for predict, plot, report)");
  sub.add_flag("--json", c->json, "print JSON");
  return Bind(c, RunFit);
}

namespace {

int FitChecked(const AnalysisCommand& c, analysis::LeastSquaresSolver::Kind solver_kind,
               const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
  if (c.fit_model == "surface") {
    const SurfaceFitRun run = FitSurface(c, all);
    WriteFitOut(c, run.file);
    PrintSurfaceFit(c, run, out);
    return 0;
  }
  const auto optima = OfPhysics(all, c.physics);
  const analysis::FitTarget target = Target(c);
  const auto points = analysis::FitPointsOf(optima, target);
  if (points.empty() && target == analysis::FitTarget::kStableFrom) {
    throw model::ValidationError("target", c.target,
                                 "opt or opt_stable: no cell of sweep " + c.sweep_id +
                                     " has a stability boundary in its grid (|lambda| never crosses 1 there, or stability is off)");
  }
  if (points.empty() && target == analysis::FitTarget::kOptStable) {
    throw model::ValidationError("target", c.target,
                                 "opt: no cell of sweep " + c.sweep_id +
                                     " has a self-stable gait in its grid the fit can use (stability off, none stable, or h <= L)");
  }
  auto solver = analysis::LeastSquaresSolver::Create(solver_kind);
  analysis::Fit fit;
  try {
    if (c.fit_model == "global") fit = analysis::FitGlobalFactor(points, *solver);
    else fit = analysis::FitPowerLaw(points, *solver);
  } catch (const analysis::FitError& e) {
    throw CommandError(std::string("cannot fit ") + c.fit_model + ": " + e.what());
  }
  analysis::FitFile file;
  file.fit = c.fit_model;
  file.sweep_id = c.sweep_id;
  file.database = c.db;
  file.solver = c.solver;
  file.cells = fit.observations;
  for (std::size_t j = 0; j < fit.names.size(); ++j) file.coefficients.push_back({fit.names[j], fit.values[j], fit.stderrs[j]});
  file.dropped_terms = fit.dropped;
  // points holds, in order, the cells TargetDeg accepts: the fitted ones, motor terms included.
  std::size_t fitted = 0;
  for (const auto& o : optima) {
    if (const auto num = analysis::TargetDeg(o, target)) {
      file.residuals.push_back(Residual(o, *num, analysis::Predict(fit, points[fitted++])));
    }
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  WriteFitOut(c, file);
  ordered_json json = {{"model", c.fit_model}, {"target", std::string(analysis::Name(target))},
                       {"solver", std::string(analysis::Name(solver_kind))}, {"cells", fit.observations}};
  for (std::size_t j = 0; j < fit.names.size(); ++j) {
    json[fit.names[j]] = fit.values[j];
    json[fit.names[j] + "_stderr"] = fit.stderrs[j];
  }
  json["rms_relative_residual"] = fit.rms_relative_residual;
  json["max_abs_relative_residual"] = fit.max_abs_relative_residual;
  json["dropped_terms"] = fit.dropped;
  if (c.json) {
    out << json.dump() << "\n";
    return 0;
  }
  const std::string of = target == analysis::FitTarget::kOptimum ? "" : std::string(" of ") + TargetLabel(target);
  out << "fit " << c.fit_model << of << " over " << fit.observations << " cells ("
      << json["solver"].get<std::string>() << ")\n";
  for (std::size_t j = 0; j < fit.names.size(); ++j) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-10s = %.6g +- %.2g\n", fit.names[j].c_str(), fit.values[j], fit.stderrs[j]);
    out << line;
  }
  for (const std::string& d : fit.dropped) out << "  not fitted: " << d << "\n";
  char line[160];
  std::snprintf(line, sizeof line, "  relative residual of %s: rms %.3g %%, max %.3g %%\n", TargetLabel(target),
                100 * fit.rms_relative_residual, 100 * fit.max_abs_relative_residual);
  out << line;
  return 0;
}

}  // namespace

int RunFit(const AnalysisCommand& c, std::ostream& out) {
  const analysis::LeastSquaresSolver::Kind solver = CheckedFitSolver(c);  // named before the database is read
  return FitChecked(c, solver, LoadOptima(c.db, c.sweep_id), out);
}

int RunFit(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
  return FitChecked(c, CheckedFitSolver(c), all, out);
}

}  // namespace hopsweep::client
