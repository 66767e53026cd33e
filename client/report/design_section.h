#pragma once

#include <string>
#include <utility>
#include <vector>

#include "client/plot/design_figures.h"
#include "client/report/figures.h"
#include "client/report/html.h"

// A stored design's report (hopsweep report DESIGN-ID, docs/design.md), from plain data: what
// was minimised, the best design as a table (or that none is feasible), its Pareto fronts and
// the search's convergence.

namespace hopsweep::client::report {

struct DesignReport {
  std::string id, name;
  std::string summary;                   // objective, evaluations, how the search ended
  std::vector<Row> best;                 // (quantity, value, unit); empty: no feasible design
  std::string no_feasible;               // said instead of the best design
  plot::ParetoData speed_front, stability_front;
  plot::ConvergenceData convergence;
};

std::string DesignSection(const DesignReport& report, FigureEmbedder& figures);

}  // namespace hopsweep::client::report
