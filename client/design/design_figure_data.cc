#include "client/design/design_figure_data.h"

#include <cmath>

namespace hopsweep::design {

plot::ParetoData ParetoDataOf(const StoredDesign& d, bool speed) {
  const std::vector<Evaluation>& all = d.run.evaluations;
  auto score = [&](const Evaluation& e) { return speed ? e.speed_m_per_s : e.stability_margin; };
  plot::ParetoData data{d.row.id, d.row.name, speed ? "forward speed (m/s)" : "stability margin 1 - |#gl|", {}, {}};
  for (std::size_t i : speed ? d.run.pareto_speed : d.run.pareto_stability) {
    data.front.push_back({score(all[i]), all[i].objective_J_per_m});
  }
  for (const Evaluation& e : all) {
    if (e.feasible) data.evaluated.push_back({score(e), e.objective_J_per_m});
  }
  return data;
}

plot::ConvergenceData ConvergenceDataOf(const StoredDesign& d) {
  plot::ConvergenceData data{d.row.id, d.row.name, d.run.best_so_far, {}, d.run.scan_evaluations};
  for (const Evaluation& e : d.run.evaluations) data.evaluated.push_back(e.feasible ? e.objective_J_per_m : NAN);
  return data;
}

plot::LinePlot DesignFigure(const StoredDesign& d, const std::string& name) {
  if (name == "convergence") return plot::ConvergencePlot(ConvergenceDataOf(d));
  return plot::ParetoPlot(ParetoDataOf(d, name == "pareto"));
}

}  // namespace hopsweep::design
