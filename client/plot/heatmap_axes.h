#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "client/plot/figure_request.h"
#include "client/plot/plot_error.h"
#include "client/plot/figures.h"

// The two columns a `hopsweep plot` heatmap is drawn over, and how its axes are shown.

namespace hopsweep::plot {

// --x and --y where given, each of which must be in `allowed`; the rest from the `varying`
// columns that are allowed, in order. Throws model::ValidationError for an axis not allowed or
// --y equal to --x, PlotError when fewer than two axes are found.
std::pair<std::string, std::string> ChooseHeatmapAxes(const FigureRequest& request, const std::vector<std::string>& varying,
                                                      const std::vector<std::string>& allowed);

// plot::AssembleGrid for this figure: its PlotError begins "plot KIND: ", as render errors do.
Grid HeatmapGrid(const FigureRequest& request, std::span<const GridPoint> points);

// Axis labels, and k shown in kN/m (PLplot would otherwise print a x10^4 exponent).
void DisplayAxes(Heatmap& map, const std::string& x, const std::string& y);

}  // namespace hopsweep::plot
