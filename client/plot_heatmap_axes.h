#pragma once

#include <string>
#include <utility>
#include <vector>

#include "client/commands.h"
#include "client/plot/figures.h"

// The two columns a `hopsweep plot` heatmap is drawn over, and how its axes are shown.

namespace hopsweep::client::plotting {

// --x and --y where given, each of which must be in `allowed`; the rest from the `varying`
// columns that are allowed, in order. Throws model::ValidationError for an axis not allowed or
// --y equal to --x, CommandError when fewer than two axes are found.
std::pair<std::string, std::string> ChooseHeatmapAxes(const PlotCommand& c, const std::vector<std::string>& varying,
                                                      const std::vector<std::string>& allowed);

// Axis labels, and k shown in kN/m (PLplot would otherwise print a x10^4 exponent).
void DisplayAxes(plot::Heatmap& map, const std::string& x, const std::string& y);

}  // namespace hopsweep::client::plotting
