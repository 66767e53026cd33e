#pragma once

#include "client/plot/figure_request.h"
#include "client/plot/plot_error.h"
#include "client/plot/figures.h"
#include "client/plot/sweep_data.h"

#include <string>
#include <utility>

// `hopsweep plot ID optimum`, `errors` and `premium`: one value per selected cell over two cell
// axes, the numeric theta0,opt (with Eq. 41's contours over it), Eq. (41)'s relative error s,
// or what self-stability costs (stable_premium_pct, analysis/cell_optima.h).

namespace hopsweep::plot {

// request.kind is kOptimum, kErrors or kPremium. Every cell column other than the two axes must
// take one value over the cells; PlotError names one that does not, and how to fix it with
// --where. kPremium throws PlotError when no cell has a self-stable gait.
Heatmap CellHeatmap(const FigureRequest& request, const SweepData& data);

// The value a cell shows in the heatmap of `kind` (kOptimum: theta0,opt in deg; kErrors: s of
// Eq. (41) in %; kPremium: stable_premium_pct): NaN where it has none.
double CellHeatmapValue(FigureKind kind, const analysis::CellOptimum& cell);

// The two cell columns CellHeatmap draws `data` over: request.x_axis and .y_axis where given,
// else the first numeric columns that vary. Throws as CellHeatmap does when there are not two.
std::pair<std::string, std::string> CellHeatmapAxes(const FigureRequest& request, const SweepData& data);

}  // namespace hopsweep::plot
