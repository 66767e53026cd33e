#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fits.h"
#include "client/analysis/surface_fit.h"
#include "client/command_error.h"
#include "client/commands.h"
#include "client/result_printer.h"
#include "core/store/results_store.h"
#include "core/model/analytic.h"
#include "core/model/units.h"
#include "core/model/validation_error.h"

// Analysis of a stored sweep (read directly from its database): error tables and fits.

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

std::vector<analysis::CellOptimum> LoadOptima(const AnalysisCommand& c) {
  if (c.db.empty()) throw CommandError("analysis reads the results database: give --db PATH");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  if (!store.Sweep(c.sweep_id)) throw CommandError("unknown sweep id " + c.sweep_id + " (not in " + c.db + ")");
  std::vector<analysis::CellOptimum> optima = analysis::CellOptima(store, c.sweep_id);
  if (optima.empty()) throw CommandError("sweep " + c.sweep_id + " has no cell with a gait");
  return optima;
}

int RunErrors(const AnalysisCommand& c, std::ostream& out) {
  ParseRowFormat(c.format);  // a bad --format is named before the database is read
  return RunErrors(c, LoadOptima(c), out);
}

int RunErrors(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& optima, std::ostream& out) {
  const RowFormat format = ParseRowFormat(c.format);
  const auto points = analysis::FitPointsOf(optima);
  std::optional<double> fitted;
  if (points.size() >= 2) {
    auto solver = analysis::LeastSquaresSolver::Create(analysis::LeastSquaresSolver::Kind::kSuiteSparseQR);
    fitted = analysis::FitGlobalFactor(points, *solver).values[0];
  }
  struct Formula {
    std::string name;
    double factor;
  };
  std::vector<Formula> formulas = {{"prefactor_free", 1.0},
                                   {"eq40", model::kPrefactorEq40},
                                   {"eq41", model::kPrefactorEq41},
                                   {"consistent", model::ConsistentPrefactor()}};
  if (fitted) formulas.push_back({"fitted", *fitted});
  std::vector<std::string> columns = {"model", "m", "k", "L", "h", "ge", "vmax", "theta0_opt_deg",
                                      "ehat_min", "error_bound_deg", "on_edge", "active_constraint"};
  for (const auto& f : formulas) {
    columns.push_back("theta0_" + f.name + "_deg");
    columns.push_back("s_" + f.name);
  }
  RowPrinter printer(format, columns, out);
  std::map<std::string, std::vector<std::vector<double>>> groups;  // --by value -> s per formula
  for (const auto& o : optima) {
    auto number_or_null = [&](const std::string& column) -> ordered_json {
      const std::optional<double> v = analysis::ShownNumber(o, column);
      return v ? ordered_json(*v) : ordered_json(nullptr);
    };
    const model::RobotParams& r = o.params.robot;
    ordered_json row = {analysis::ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m,
                        number_or_null("ge"), number_or_null("vmax"),
                        o.theta0_opt_deg, o.ehat_min, o.error_bound_deg, o.on_edge ? "yes" : "no",
                        analysis::ActiveConstraint(o)};
    const auto an = PrefactorFree(o);
    std::vector<double> s_values;
    for (const auto& f : formulas) {
      if (!an) { row.push_back(nullptr); row.push_back(nullptr); continue; }
      const double theta = f.factor * *an / model::kDegToRad;
      const double s = 100.0 * (o.theta0_opt_deg - theta) / o.theta0_opt_deg;
      row.push_back(theta);
      row.push_back(s);
      s_values.push_back(s);
    }
    printer.Row(row);
    if (an) {
      const std::string group =
          c.by.empty() || !analysis::FindCellField(c.by) ? "all" : c.by + "=" + analysis::CellText(o, c.by);
      groups[group].push_back(s_values);
    }
  }
  printer.Finish();
  if (format == RowFormat::kTable) {
    // Summary rows: mean, spread (standard deviation) and max |s| of each formula, per group.
    out << "\nsummary of s (%)" << (c.by.empty() ? "" : " by " + c.by) << ":\n";
    std::vector<std::string> summary_columns = {"group", "cells"};
    for (const auto& f : formulas) {
      for (const char* stat : {"mean", "spread", "max_abs"}) summary_columns.push_back(f.name + "_" + stat);
    }
    RowPrinter summary(RowFormat::kTable, summary_columns, out);
    for (const auto& [group, rows] : groups) {
      ordered_json row = {group, rows.size()};
      for (std::size_t f = 0; f < formulas.size(); ++f) {
        double sum = 0, sq = 0, max_abs = 0;
        for (const auto& r : rows) {
          sum += r[f];
          sq += r[f] * r[f];
          max_abs = std::max(max_abs, std::abs(r[f]));
        }
        const double n = static_cast<double>(rows.size());
        const double mean = sum / n;
        row.push_back(mean);
        row.push_back(std::sqrt(std::max(0.0, sq / n - mean * mean)));
        row.push_back(max_abs);
      }
      summary.Row(row);
    }
    summary.Finish();
  }
  return 0;
}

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

analysis::FitResidual Residual(const analysis::CellOptimum& o, double theta_fit_rad) {
  const double num = o.theta0_opt_deg * model::kDegToRad;
  const model::RobotParams& r = o.params.robot;
  return {analysis::ModelName(o), r.mass_kg, r.stiffness_N_per_m, r.leg_length_m, o.apex_height_m, o.theta0_opt_deg,
          theta_fit_rad / model::kDegToRad, (num - theta_fit_rad) / num};
}

void WriteFitOut(const AnalysisCommand& c, const analysis::FitFile& file) {
  if (!c.out.empty()) analysis::WriteFitFile(c.out, file);
}

std::string Short(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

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

int RunSurfaceFit(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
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
  analysis::SurfaceFit fit;
  try {
    fit = analysis::FitCorrectionSurface(points, *solver, options);
  } catch (const analysis::FitError& e) {
    throw CommandError(std::string("cannot fit surface: ") + e.what());
  }
  analysis::FitFile file;
  file.fit = "surface";
  file.sweep_id = c.sweep_id;
  file.database = c.db;
  file.solver = c.solver;
  file.cells = fit.observations;
  file.dropped_terms = fit.dropped;
  file.surface = analysis::FitFileSurface{fit.surface, physics, fit.lambda, fit.lambda_from_gcv ? "gcv" : "given",
                                          fit.gcv_score, fit.effective_dof, fit.loo_rms_relative};
  for (std::size_t i = 0; i < used.size(); ++i) {
    file.residuals.push_back(Residual(*used[i], (1.0 + fit.residuals[i]) * points[i].theta_num_rad));
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  WriteFitOut(c, file);
  if (c.json) {
    ordered_json json = analysis::ToJson(file);
    json["model"] = "surface";
    json["trace_exact"] = fit.trace_exact;
    json["loo_exact"] = fit.loo_exact;
    out << json.dump() << "\n";
    return 0;
  }
  char line[256];
  out << "fit surface over " << fit.observations << " cells of physics model " << physics << " ("
      << analysis::Name(SolverKind(c.solver)) << ")\n  axes:";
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
  return 0;
}

// The fit's options that need no data: the solver it names, or the error for a bad one.
analysis::LeastSquaresSolver::Kind CheckedFitSolver(const AnalysisCommand& c) {
  if (c.fit_model != "global" && c.fit_model != "powerlaw" && c.fit_model != "surface") {
    throw model::ValidationError("model", c.fit_model, "one of global|powerlaw|surface");
  }
  const analysis::LeastSquaresSolver::Kind solver_kind = SolverKind(c.solver);
  if (!c.lambda.empty() && c.fit_model != "surface") throw CommandError("--lambda applies to --model surface only");
  return solver_kind;
}

}  // namespace

int RunFit(const AnalysisCommand& c, std::ostream& out) {
  CheckedFitSolver(c);  // bad options are named before the database is read
  return RunFit(c, LoadOptima(c), out);
}

int RunFit(const AnalysisCommand& c, const std::vector<analysis::CellOptimum>& all, std::ostream& out) {
  const analysis::LeastSquaresSolver::Kind solver_kind = CheckedFitSolver(c);
  if (c.fit_model == "surface") return RunSurfaceFit(c, all, out);
  const auto optima = OfPhysics(all, c.physics);
  const auto points = analysis::FitPointsOf(optima);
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
  // points holds, in order, the cells PrefactorFree accepts: the fitted ones, motor terms included.
  std::size_t fitted = 0;
  for (const auto& o : optima) {
    if (PrefactorFree(o)) file.residuals.push_back(Residual(o, analysis::Predict(fit, points[fitted++])));
  }
  file.rms_relative_residual = fit.rms_relative_residual;
  file.max_abs_relative_residual = fit.max_abs_relative_residual;
  WriteFitOut(c, file);
  ordered_json json = {{"model", c.fit_model}, {"solver", std::string(analysis::Name(solver_kind))},
                       {"cells", fit.observations}};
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
  out << "fit " << c.fit_model << " over " << fit.observations << " cells (" << json["solver"].get<std::string>() << ")\n";
  for (std::size_t j = 0; j < fit.names.size(); ++j) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-10s = %.6g +- %.2g\n", fit.names[j].c_str(), fit.values[j], fit.stderrs[j]);
    out << line;
  }
  for (const std::string& d : fit.dropped) out << "  not fitted: " << d << "\n";
  char line[160];
  std::snprintf(line, sizeof line, "  relative residual of theta0,opt: rms %.3g %%, max %.3g %%\n",
                100 * fit.rms_relative_residual, 100 * fit.max_abs_relative_residual);
  out << line;
  return 0;
}

}  // namespace hopsweep::client
