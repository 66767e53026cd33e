#pragma once

#include "client/plot/figure_request.h"
#include "client/plot/plot_error.h"
#include "client/plot/figures.h"
#include "client/plot/sweep_data.h"

// `hopsweep plot ID curves` and `motor`: e_hat along theta0, one curve per selected cell, with
// each cell's optimum marked (cf. the paper's Fig. 3 and Fig. 6).

namespace hopsweep::plot {

// A kMotor request draws only the voltage-limited cells and the same robots' other motors, with the
// motor-saturated runs shaded and theta0,crit marked (simulated and by Eqs. 36 + 48). Throws
// PlotError for more curves than fit one plot, no gait among the samples, or (motor) no
// voltage limit in any cell.
LinePlot CurvePlot(const FigureRequest& request, const SweepData& data);

// A legend beyond this many curves is unreadable: CurvePlot refuses more cells.
inline constexpr std::size_t kMaxCurves = 16;

}  // namespace hopsweep::plot
