#pragma once

#include "client/analysis/fit_file.h"
#include "client/plot/figure_request.h"
#include "client/plot/plot_error.h"
#include "client/plot/figures.h"

// `hopsweep plot ID surface` and `residuals`: heatmaps of a fit file (`hopsweep fit --out`;
// format in docs/plots.md), the fitted correction factor c or the fit's relative residuals.

namespace hopsweep::plot {

// The fit file request.fit_path, read by analysis::ReadFitFile. Throws PlotError without a fit
// file or for a fit of another sweep, FitFileError for an unreadable or malformed file.
analysis::FitFile ReadPlotFit(const FigureRequest& request);

// Throws PlotError when `fit` is a fit of another sweep than request.sweep_id.
void CheckFitOfSweep(const FigureRequest& request, const analysis::FitFile& fit);

// c over two of the surface's axes, the others at their middle node (said in the subtitle).
// Throws PlotError for a fit that is not a surface.
Heatmap SurfaceHeatmap(const FigureRequest& request, const analysis::FitFile& fit);

// The relative residuals in %, over two of m, k, L, h; residuals that differ only in the other
// axes share a cell, which shows the largest |residual|. Throws PlotError without residuals.
Heatmap ResidualHeatmap(const FigureRequest& request, const analysis::FitFile& fit);

}  // namespace hopsweep::plot
