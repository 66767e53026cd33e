#pragma once

#include "client/commands.h"
#include "client/plot/figures.h"
#include "client/plot_sweep_data.h"

// `hopsweep plot ID optimum` and `errors`: one value per selected cell over two cell axes, the
// numeric theta0,opt (with Eq. 41's contours over it) or Eq. (41)'s relative error s.

namespace hopsweep::client::plotting {

// c.kind is "optimum" or "errors". Every cell column other than the two axes must take one
// value over the cells; CommandError names one that does not, and how to fix it with --where.
plot::Heatmap CellHeatmap(const PlotCommand& c, const SweepData& data);

}  // namespace hopsweep::client::plotting
