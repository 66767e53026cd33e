#pragma once

#include <string>

#include "client/plot/figure_request.h"
#include "client/plot/figures.h"

// Renders a built figure for a request, to a file or in memory: a PlotError of the renderer (an
// unwritable file, a broken grid) comes back beginning "plot KIND: ", like the builders' own
// messages.

namespace hopsweep::plot {

void RenderFigure(const FigureRequest& request, const LinePlot& plot, const std::string& path);
void RenderFigure(const FigureRequest& request, const Heatmap& map, const std::string& path);
// The same, drawn in memory: the PNG's or SVG's bytes.
std::string RenderFigureBytes(const FigureRequest& request, const LinePlot& plot, Device device);
std::string RenderFigureBytes(const FigureRequest& request, const Heatmap& map, Device device);

}  // namespace hopsweep::plot
