#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/design/design_search.h"

// A design run's best design as table rows, and its one-line summary: what the report (hopsweep
// report DESIGN-ID) and the dashboard's design page both show, so they say the same.

namespace hopsweep::design {

// (quantity, value, unit) rows: every design variable, theta0, e_hat, lambda, forward speed, the
// voltage margin (when a motor limits it) and the active constraints. Empty: no feasible design.
std::vector<std::vector<nlohmann::ordered_json>> BestDesignRows(const DesignSpec& spec, const DesignRun& run);

// "MESSAGE; minimised OBJECTIVE over N evaluations (STOP)".
std::string DesignSummary(const DesignSpec& spec, const DesignRun& run);

}  // namespace hopsweep::design
