#pragma once

#include "client/analysis/fit_file.h"
#include "client/commands.h"
#include "client/plot/figures.h"

// `hopsweep plot ID surface` and `residuals`: heatmaps of a fit file (`hopsweep fit --out`;
// format in docs/plots.md), the fitted correction factor c or the fit's relative residuals.

namespace hopsweep::client::plotting {

// The fit file c.fit_path, read by analysis::ReadFitFile. Throws CommandError without --fit,
// with ReadFitFile's message for an unreadable or malformed file, and for a fit of another sweep.
analysis::FitFile ReadPlotFit(const PlotCommand& c);

// c over two of the surface's axes, the others at their middle node (said in the subtitle).
// Throws CommandError for a fit that is not a surface.
plot::Heatmap SurfaceHeatmap(const PlotCommand& c, const analysis::FitFile& fit);

// The relative residuals in %, over two of m, k, L, h; residuals that differ only in the other
// axes share a cell, which shows the largest |residual|. Throws CommandError without residuals.
plot::Heatmap ResidualHeatmap(const PlotCommand& c, const analysis::FitFile& fit);

}  // namespace hopsweep::client::plotting
