#pragma once

#include <string>

#include "client/plot/figures.h"

// A figure's data as CSV, the file the report offers beside each figure's SVG: what was drawn,
// not what was stored (hopsweep query gives that). Pure: a figure struct in, CSV text out.

namespace hopsweep::plot {

// Columns series, x, y: one row per point of every series (series = its legend label), then
// one row per marked point (series "<label>: marked") and stability boundary
// ("<label>: boundary"); x and y in the figure's units (its axis titles say which).
std::string FigureCsv(const LinePlot& plot);

// Columns x, y, z: one row per grid node, z empty where there is no value.
std::string FigureCsv(const Heatmap& map);

}  // namespace hopsweep::plot
