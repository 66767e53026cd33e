#pragma once

#include "client/plot/figure_request.h"
#include "client/plot/plot_error.h"
#include "client/plot/figures.h"
#include "client/plot/sweep_data.h"

// `hopsweep plot ID optimum` and `errors`: one value per selected cell over two cell axes, the
// numeric theta0,opt (with Eq. 41's contours over it) or Eq. (41)'s relative error s.

namespace hopsweep::plot {

// request.kind is kOptimum or kErrors. Every cell column other than the two axes must take one
// value over the cells; PlotError names one that does not, and how to fix it with --where.
Heatmap CellHeatmap(const FigureRequest& request, const SweepData& data);

}  // namespace hopsweep::plot
