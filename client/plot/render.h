#pragma once

#include <string>

#include "client/plot/figure_request.h"
#include "client/plot/figures.h"

// Renders a built figure for a request: a PlotError of the renderer (an unwritable file, a
// broken grid) comes back beginning "plot KIND: ", like the builders' own messages.

namespace hopsweep::plot {

void RenderFigure(const FigureRequest& request, const LinePlot& plot, const std::string& path);
void RenderFigure(const FigureRequest& request, const Heatmap& map, const std::string& path);

}  // namespace hopsweep::plot
