#pragma once

#include <plplot.h>

#include <functional>
#include <string>
#include <utility>

#include "client/plot/plot_stream.h"

// What every figure's page shares: the palette's indices, drawing a page into memory, the
// titles, filled rectangles and padded ranges. Internal to client/plot/.

namespace hopsweep::plot {

// Colour map 0 indices (plot_stream.cc sets the palette).
constexpr PLINT kWhite = 0, kBlack = 1, kFirstSeries = 2, kSeriesColours = 10, kShade = 12,
                kLightGrey = 13, kDarkGrey = 14, kContour = 5;  // contours: red

// Opens a PLplot stream in memory, runs `draw` on it and returns the PNG's or SVG's bytes.
std::string RenderToBytes(Device device, int width_px, int height_px, const std::function<void()>& draw);

// Writes the bytes `render` makes for the device `path` names (.png or .svg) to a temporary
// file beside it and renames that into place: a failure leaves no partial file. PlotError for
// another extension or an unwritable path (checked before anything is drawn).
void WriteFigureFile(const std::string& path, const std::function<std::string(Device)>& render);

void Titles(const std::string& title, const std::string& subtitle, const std::string& x_label,
            const std::string& y_label);

void FillRect(double x0, double x1, double y0, double y1);

// [lo, hi] widened by `fraction` of its length on each side (a fixed pad when hi <= lo).
std::pair<double, double> Padded(double lo, double hi, double fraction);

}  // namespace hopsweep::plot
