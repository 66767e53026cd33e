#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/cli/command_list.h"
#include "client/commands/core_commands.h"
#include "core/model/params.h"

// Analysis of stored sweeps, read from their database: the optimum table (`optimum ID`), the
// paper's formulas' errors, correction fits, predictions from a fit file, figures and the HTML
// report. What hopsweep-analysis runs (SQLite, SuiteSparse, PLplot; no DDS).

namespace hopsweep::client {

// errors and fit.
struct AnalysisCommand {
  std::string sweep_id;
  std::string db;
  std::string format = "table";
  std::string by;                 // errors: summarise per value of this parameter column
  std::string fit_model = "global";
  std::string solver = "spqr";
  std::string lambda;             // fit surface: smoothing weight >= 0; empty: chosen by GCV
  std::string physics;            // fit: only cells of this physics model (surface default: full)
  std::string target = "opt";     // fit: opt | stable_from | opt_stable (global and powerlaw)
  std::string out;                // fit: also write the fit file (docs: fit file format) here
  bool json = false;
};

// Per-cell optima of the stored sweep `sweep_id` in `db`; CommandError naming what is missing
// (no --db, an unknown sweep, no cell with a gait).
std::vector<analysis::CellOptimum> LoadOptima(const std::string& db, const std::string& sweep_id);

// `optimum ID --db DB [--by m,k,...]`: the stored sweep's optimum surface.
int RunStoredOptima(const StoredOptimaCommand& command, std::ostream& out);

int RunErrors(const AnalysisCommand& command, std::ostream& out);
int RunFit(const AnalysisCommand& command, std::ostream& out);
// RunErrors and RunFit on the sweep's optima already loaded (LoadOptima's, not empty).
int RunErrors(const AnalysisCommand& command, const std::vector<analysis::CellOptimum>& optima, std::ostream& out);
int RunFit(const AnalysisCommand& command, const std::vector<analysis::CellOptimum>& optima, std::ostream& out);

// hopsweep plot ID KIND: one figure of a stored sweep (or of a fit file) to a .png or .svg file;
// kinds and options in docs/plots.md. Nothing is written when the input is rejected.
struct PlotCommand {
  std::string sweep_id;
  std::string kind;              // curves | optimum | errors | motor | surface | residuals
  std::string db;
  std::string out;               // FILE.png or FILE.svg
  std::string fit_path;          // a `hopsweep fit --out` file (surface, residuals)
  std::string x_axis, y_axis;    // heatmap axes (cell columns); empty: the first two that vary
  std::string where;             // selects cells: those with a sample matching the filter
};

int RunPlot(const PlotCommand& command, std::ostream& out);

// hopsweep report ID --out DIR: DIR/index.html (one self-contained page: summary, tables, fits,
// every applicable plot embedded) and DIR/optima.csv, errors.csv, samples.csv.
struct ReportCommand {
  std::string sweep_id;
  std::string db;
  std::string out_dir;
  std::string fit_path;
};

int RunReport(const ReportCommand& command, std::ostream& out);

// theta0,opt predicted by a fit file (`fit --out`) at one robot; defaults as the robot flags'.
struct PredictCommand {
  std::string fit_path;
  model::RobotParams robot;       // m, k, L, g used; defaults: the paper's Sec. V robot
  model::MotorParams motor;       // km, ge, r: used by a power law with motor terms
  double apex_height_m = 0.0;     // h, m, required, > L
  bool json = false;
};

int RunPredict(const PredictCommand& command, std::ostream& out);

}  // namespace hopsweep::client
