#include "client/plot/design_figures.h"

#include <algorithm>
#include <cmath>

#include "client/plot/plot_error.h"

namespace hopsweep::plot {

bool IsDesignFigure(const std::string& name) {
  for (const DesignFigureName& f : kDesignFigures) {
    if (name == f.name) return true;
  }
  return false;
}

LinePlot ParetoPlot(const ParetoData& data) {
  if (data.front.empty()) throw PlotError("plot pareto: design " + data.design_id + " has no feasible design to draw");
  LinePlot p;
  p.title = "Pareto front: e_hat against " + data.score_label;
  p.subtitle = data.design_name + " (" + data.design_id + "), " + std::to_string(data.evaluated.size()) +
               " feasible designs evaluated";
  p.x_label = data.score_label;
  p.y_label = "e_hat at the chosen gait (J/m)";
  std::vector<DesignPoint> front = data.front;
  std::sort(front.begin(), front.end(), [](const DesignPoint& a, const DesignPoint& b) { return a.score < b.score; });
  Series line;
  line.label = "non-dominated designs";
  for (const DesignPoint& f : front) {
    line.x.push_back(f.score);
    line.y.push_back(f.ehat);
  }
  p.series.push_back(line);
  // The evaluated designs as marks, up to one front's height above it: far dearer designs would
  // flatten the front into one line.
  double lo = INFINITY, hi = -INFINITY;
  for (const DesignPoint& f : front) {
    lo = std::min(lo, f.ehat);
    hi = std::max(hi, f.ehat);
  }
  const double cap = hi + std::max(hi - lo, 1e-3 * hi);
  for (const DesignPoint& e : data.evaluated) {
    if (e.ehat <= cap && std::isfinite(e.score)) p.points.push_back({0, e.score, e.ehat});
  }
  p.points_label = "evaluated designs";
  return p;
}

LinePlot ConvergencePlot(const ConvergenceData& data) {
  LinePlot p;
  p.title = "Convergence: least e_hat after each evaluation";
  p.subtitle = data.design_name + " (" + data.design_id + "), " + std::to_string(data.best_so_far.size()) + " evaluations";
  p.x_label = "evaluation";
  p.y_label = "e_hat (J/m)";
  // Only within twice the final best: the scan's far ends (30x dearer here) would flatten the
  // local search's steps into the axis.
  double final_best = NAN;
  for (double v : data.best_so_far) final_best = std::isfinite(v) ? v : final_best;
  if (!std::isfinite(final_best)) {
    throw PlotError("plot convergence: design " + data.design_id + " has no feasible design to draw");
  }
  const double cap = 2 * final_best;
  p.subtitle += "; e_hat up to twice the best shown";
  Series best;
  best.label = "least feasible e_hat so far";
  for (std::size_t i = 0; i < data.best_so_far.size(); ++i) {
    if (!(data.best_so_far[i] <= cap)) continue;
    best.x.push_back(static_cast<double>(i + 1));
    best.y.push_back(data.best_so_far[i]);
  }
  p.series.push_back(best);
  for (std::size_t i = 0; i < data.evaluated.size(); ++i) {
    if (data.evaluated[i] <= cap) p.points.push_back({0, static_cast<double>(i + 1), data.evaluated[i]});
  }
  p.points_label = "feasible evaluations";
  if (data.scan_evaluations > 0) p.markers.push_back({static_cast<double>(data.scan_evaluations) + 0.5, "end of the scan"});
  return p;
}

}  // namespace hopsweep::plot
