#pragma once

#include <string>
#include <vector>

#include "client/plot/figures.h"

// A design's figures (hopsweep design, docs/design.md) from plain data: a Pareto front (e_hat
// against forward speed or stability margin) over every feasible evaluated design, and the
// search's convergence (the least e_hat after each evaluation).

namespace hopsweep::plot {

struct DesignPoint {
  double score = 0;  // speed (m/s) or margin 1 - |lambda|
  double ehat = 0;   // J/m
};

struct ParetoData {
  std::string design_id, design_name;
  std::string score_label;               // x axis, e.g. "forward speed (m/s)"
  std::vector<DesignPoint> front;        // non-dominated, ascending e_hat
  std::vector<DesignPoint> evaluated;    // every feasible evaluation
};

struct ConvergenceData {
  std::string design_id, design_name;
  std::vector<double> best_so_far;       // J/m per evaluation, NaN before the first feasible
  std::vector<double> evaluated;         // J/m per evaluation, NaN where infeasible
  std::size_t scan_evaluations = 0;      // the scan's end, marked
};

// A design's figures by their names on the command line and the dashboard, with the caption
// the report and the dashboard give them, in the report's order: every view's one list.
struct DesignFigureName {
  const char* name;
  const char* caption;
};
inline constexpr DesignFigureName kDesignFigures[] = {
    {"pareto", "e_hat against forward speed"},
    {"pareto_stability", "e_hat against the stability margin 1 - |lambda|"},
    {"convergence", "the least feasible e_hat after each evaluation"},
};
bool IsDesignFigure(const std::string& name);

// Throws PlotError when there is nothing to draw (no feasible design).
LinePlot ParetoPlot(const ParetoData& data);
LinePlot ConvergencePlot(const ConvergenceData& data);

}  // namespace hopsweep::plot
