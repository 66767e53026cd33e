#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "client/design/design_search.h"

// A design run as one JSON object (the codec `hopsweep design --json` prints) and as text.
// JSON: best (null when no design is feasible) with params (every design variable by its spec
// name), theta0_deg, ehat, apex_eigenvalue, stability_margin, speed_m_per_s, voltage_margin_V,
// active_constraints; evaluations, feasible_evaluations, scan_evaluations, samples, stop,
// message; pareto {speed, stability}; convergence (the best objective after each evaluation);
// trace (every evaluation in order).

namespace hopsweep::design {

nlohmann::json DesignRunToJson(const DesignSpec& spec, const DesignRun& run);
std::string DesignRunToText(const DesignSpec& spec, const DesignRun& run);

// "no evaluated design is feasible (N evaluated; first: WHY)": said instead of a best design.
std::string NoFeasibleMessage(const DesignRun& run);

}  // namespace hopsweep::design
