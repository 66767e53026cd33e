#pragma once

#include <string>

#include "client/design/stored_design.h"
#include "client/plot/design_figures.h"

// A stored design's figures' plain data (plot pareto|pareto_stability|convergence, the report,
// the dashboard's design page): one copy for every view of a design.

namespace hopsweep::design {

// speed: e_hat against forward speed, else against the stability margin.
plot::ParetoData ParetoDataOf(const StoredDesign& design, bool speed);
plot::ConvergenceData ConvergenceDataOf(const StoredDesign& design);
// The figure of plot::kDesignFigures called `name` (pareto, pareto_stability or convergence).
plot::LinePlot DesignFigure(const StoredDesign& design, const std::string& name);

}  // namespace hopsweep::design
