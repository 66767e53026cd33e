#pragma once

#include "client/commands.h"
#include "client/plot/figures.h"
#include "client/plot_sweep_data.h"

// `hopsweep plot ID curves` and `motor`: e_hat along theta0, one curve per selected cell, with
// each cell's optimum marked (cf. the paper's Fig. 3 and Fig. 6).

namespace hopsweep::client::plotting {

// With `motor`, only the voltage-limited cells and the same robots' other motors, with the
// motor-saturated runs shaded and theta0,crit marked (simulated and by Eqs. 36 + 48). Throws
// CommandError for more curves than fit one plot, no gait among the samples, or (motor) no
// voltage limit in any cell.
plot::LinePlot CurvePlot(const PlotCommand& c, const SweepData& data, bool motor);

}  // namespace hopsweep::client::plotting
