#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fit_run.h"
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

// --lambda: empty (chosen by GCV) or a number >= 0.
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

namespace {

void PrintSurfaceFit(const AnalysisCommand& c, const analysis::FitOptions& options, const analysis::SurfaceFitRun& run,
                     std::ostream& out) {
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
      << " (" << analysis::Name(options.solver) << ")\n  axes:";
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

// The fit's options from the flags, checked before any data is read.
analysis::FitOptions FitOptionsOf(const AnalysisCommand& c) {
  analysis::FitOptions options;
  options.sweep_id = c.sweep_id;
  options.database = c.db;
  const std::optional<analysis::FitModel> fit_model = analysis::ParseFitModel(c.fit_model);
  if (!fit_model) throw model::ValidationError("model", c.fit_model, "one of global|powerlaw|surface");
  options.model = *fit_model;
  const std::optional<analysis::LeastSquaresSolver::Kind> solver = analysis::ParseSolverFlag(c.solver);
  if (!solver) throw model::ValidationError("solver", c.solver, "one of spqr|dense");
  options.solver = *solver;
  const bool surface = options.model == analysis::FitModel::kSurface;
  if (!c.lambda.empty() && !surface) throw CommandError("--lambda applies to --model surface only");
  const std::optional<analysis::FitTarget> target = analysis::ParseFitTarget(c.target);
  if (!target) throw model::ValidationError("target", c.target, "one of opt|stable_from|opt_stable");
  options.target = *target;
  if (options.target != analysis::FitTarget::kOptimum && surface) {
    throw model::ValidationError("target", c.target, "opt with --model surface (global and powerlaw fit the stable targets)");
  }
  // A fit file is read as a fit of theta0,opt (predict, plot, report): it holds that target only.
  if (options.target != analysis::FitTarget::kOptimum && !c.out.empty()) {
    throw model::ValidationError("target", c.target, "opt with --out (fit files hold fits of theta0,opt)");
  }
  options.lambda = ParseLambda(c.lambda);
  options.physics = c.physics;
  return options;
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

int FitChecked(const AnalysisCommand& c, const analysis::FitOptions& options,
               const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
  if (options.model == analysis::FitModel::kSurface) {
    const analysis::SurfaceFitRun run = analysis::FitSurface(options, all);
    WriteFitOut(c, run.file);
    PrintSurfaceFit(c, options, run, out);
    return 0;
  }
  const analysis::FactorFitRun run = analysis::FitFactor(options, all);
  const analysis::Fit& fit = run.fit;
  const analysis::FitTarget target = options.target;
  const analysis::LeastSquaresSolver::Kind solver_kind = options.solver;
  WriteFitOut(c, run.file);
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
  const analysis::FitOptions options = FitOptionsOf(c);  // named before the database is read
  return FitChecked(c, options, LoadOptima(c.db, c.sweep_id), out);
}

int RunFit(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
  return FitChecked(c, FitOptionsOf(c), all, out);
}

}  // namespace hopsweep::client
