#pragma once

#include <string>

#include "client/design/stored_design.h"
#include "client/plot/design_figures.h"

// A stored design's figures' plain data (plot pareto|pareto_stability|convergence, the report).

namespace hopsweep::client {

// speed: e_hat against forward speed, else against the stability margin.
plot::ParetoData ParetoDataOf(const design::StoredDesign& design, bool speed);
plot::ConvergenceData ConvergenceDataOf(const design::StoredDesign& design);

}  // namespace hopsweep::client
