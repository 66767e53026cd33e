#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fits.h"
#include "client/command_error.h"
#include "client/commands.h"
#include "client/result_printer.h"
#include "coordinator/store/results_store.h"
#include "worker/model/analytic.h"
#include "worker/model/validation_error.h"

// Analysis of a stored sweep (read directly from its database): error tables and fits.

namespace hopsweep::client {
namespace {

using nlohmann::ordered_json;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::vector<analysis::CellOptimum> LoadOptima(const AnalysisCommand& c) {
  if (c.db.empty()) throw CommandError("analysis reads the results database: give --db PATH");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  if (!store.Sweep(c.sweep_id)) throw CommandError("unknown sweep id " + c.sweep_id + " (not in " + c.db + ")");
  std::vector<analysis::CellOptimum> optima = analysis::CellOptima(store, c.sweep_id);
  if (optima.empty()) throw CommandError("sweep " + c.sweep_id + " has no cell with a gait");
  return optima;
}

std::optional<double> PrefactorFree(const analysis::CellOptimum& o) {
  model::RobotParams robot;
  robot.mass_kg = o.m;
  robot.stiffness_N_per_m = o.k;
  robot.leg_length_m = o.L;
  robot.gravity_m_per_s2 = o.g;
  return model::PrefactorFreeOptimum(robot, o.h);
}

std::vector<analysis::FitPoint> FitPoints(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<analysis::FitPoint> points;
  for (const auto& o : optima) {
    const auto an = PrefactorFree(o);
    if (!an) continue;  // h <= L: the paper's formulas do not apply
    points.push_back({o.theta0_opt_deg * kDeg, *an, o.m, o.k, o.h - o.L, o.L});
  }
  return points;
}

analysis::LeastSquaresSolver::Kind SolverKind(const std::string& name) {
  if (name == "spqr") return analysis::LeastSquaresSolver::Kind::kSuiteSparseQR;
  if (name == "dense") return analysis::LeastSquaresSolver::Kind::kDenseQR;
  throw model::ValidationError("solver", name, "one of spqr|dense");
}

}  // namespace

int RunErrors(const AnalysisCommand& c, std::ostream& out) {
  const RowFormat format = ParseRowFormat(c.format);
  const auto optima = LoadOptima(c);
  const auto points = FitPoints(optima);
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
  std::vector<std::string> columns = {"model", "m", "k", "L", "h", "theta0_opt_deg", "ehat_min",
                                      "error_bound_deg", "on_edge"};
  for (const auto& f : formulas) {
    columns.push_back("theta0_" + f.name + "_deg");
    columns.push_back("s_" + f.name);
  }
  RowPrinter printer(format, columns, out);
  std::map<std::string, std::vector<std::vector<double>>> groups;  // --by value -> s per formula
  for (const auto& o : optima) {
    ordered_json row = {o.model, o.m, o.k, o.L, o.h, o.theta0_opt_deg, o.ehat_min, o.error_bound_deg,
                        o.on_edge ? "yes" : "no"};
    const auto an = PrefactorFree(o);
    std::vector<double> s_values;
    for (const auto& f : formulas) {
      if (!an) { row.push_back(nullptr); row.push_back(nullptr); continue; }
      const double theta = f.factor * *an / kDeg;
      const double s = 100.0 * (o.theta0_opt_deg - theta) / o.theta0_opt_deg;
      row.push_back(theta);
      row.push_back(s);
      s_values.push_back(s);
    }
    printer.Row(row);
    if (an) {
      const std::string group = c.by.empty() ? "all" : (o.cell.count(c.by) ? c.by + "=" + o.cell.at(c.by) : "all");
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

int RunFit(const AnalysisCommand& c, std::ostream& out) {
  const auto points = FitPoints(LoadOptima(c));
  auto solver = analysis::LeastSquaresSolver::Create(SolverKind(c.solver));
  analysis::Fit fit;
  try {
    if (c.fit_model == "global") fit = analysis::FitGlobalFactor(points, *solver);
    else if (c.fit_model == "powerlaw") fit = analysis::FitPowerLaw(points, *solver);
    else throw model::ValidationError("model", c.fit_model, "one of global|powerlaw");
  } catch (const analysis::FitError& e) {
    throw CommandError(std::string("cannot fit ") + c.fit_model + ": " + e.what());
  }
  ordered_json json = {{"model", c.fit_model}, {"solver", std::string(analysis::Name(SolverKind(c.solver)))},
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
