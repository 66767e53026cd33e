#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

// What one figure of a stored sweep shows, as `hopsweep plot` and the report ask for it. The
// figure builders (curves.h, cell_heatmaps.h, fit_heatmaps.h) take it with plain data and return
// a figure to render; they read no database and parse no flags.

namespace hopsweep::plot {

enum class FigureKind { kCurves, kOptimum, kErrors, kMotor, kSurface, kResiduals, kPremium };

// "curves", "optimum", ...: the name `hopsweep plot` takes and its messages use.
std::string_view Name(FigureKind kind);
std::optional<FigureKind> ParseFigureKind(std::string_view name);
// Every name, "curves|optimum|...", for a message listing the allowed kinds.
std::string FigureKindNames();

struct FigureRequest {
  std::string sweep_id;          // said in the subtitle and in messages
  FigureKind kind = FigureKind::kCurves;
  std::string x_axis, y_axis;    // heatmap axes (cell columns); empty: the first two that vary
  std::string fit_path;          // surface, residuals: the fit file, named in messages
  // Cell columns a panel of several holds fixed (the report draws one heatmap per value of the
  // columns that are neither axis nor constant): named in the subtitle with their values.
  std::vector<std::string> panel_columns;
};

// "plot KIND": how a figure's messages begin.
std::string PlotPrefix(const FigureRequest& request);

}  // namespace hopsweep::plot
