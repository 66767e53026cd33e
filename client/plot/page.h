#pragma once

#include <plplot.h>

#include <functional>
#include <string>
#include <utility>

// What every figure's page shares: the palette's indices, writing through a temporary file,
// the titles, filled rectangles and padded ranges. Internal to client/plot/.

namespace hopsweep::plot {

// Colour map 0 indices (plot_stream.cc sets the palette).
constexpr PLINT kWhite = 0, kBlack = 1, kFirstSeries = 2, kSeriesColours = 10, kShade = 12,
                kLightGrey = 13, kDarkGrey = 14, kContour = 5;  // contours: red

// Opens a PLplot stream on a temporary file beside `path`, runs `draw` on it, and renames the
// file into place once PLplot has closed it; on an exception the temporary file is removed.
void RenderToFile(const std::string& path, int width_px, int height_px, const std::function<void()>& draw);

void Titles(const std::string& title, const std::string& subtitle, const std::string& x_label,
            const std::string& y_label);

void FillRect(double x0, double x1, double y0, double y1);

// [lo, hi] widened by `fraction` of its length on each side (a fixed pad when hi <= lo).
std::pair<double, double> Padded(double lo, double hi, double fraction);

}  // namespace hopsweep::plot
