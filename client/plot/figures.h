#pragma once

#include <optional>
#include <string>
#include <vector>

#include "client/plot/plot_data.h"
#include "client/plot/plot_stream.h"

// The figures hopsweep draws, as plain data, and one function each that renders it with PLplot
// in memory to PNG or SVG bytes (RenderBytes), or to a file chosen by its extension (Render:
// written to a temporary file next to `path` and renamed, so a failure leaves no partial file).
// Text may use PLplot escapes (#gh = theta, #d/#u = sub/superscript) or UTF-8. Throws PlotError
// on bad input.

namespace hopsweep::plot {

struct Series {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;
  // Per segment (x[i], x[i+1]): dashed or solid, overriding `dashed` (e.g. dashed where a gait
  // is not self-stable). Empty: every segment as `dashed` says; else x.size() - 1 entries.
  std::vector<bool> segment_dashed;
};

// A marked point of a series (e.g. its optimum), drawn as a filled circle in the series' colour.
struct PointMark {
  std::size_t series = 0;  // index into LinePlot::series
  double x = 0, y = 0;
};

// A vertical line across the plot (e.g. a critical angle), with a legend entry.
struct VerticalLine {
  double x = 0;
  std::string label;
};

struct LinePlot {
  std::string title, subtitle, x_label, y_label;
  std::vector<Series> series;
  std::vector<PointMark> points;
  std::string points_label;          // legend entry for the marks ("optimum"); empty: none
  std::vector<Interval> shaded;      // x-intervals shaded over the full height
  std::string shaded_label;          // legend entry for them
  std::vector<VerticalLine> markers;
  // Second kind of marked point (e.g. where a curve's stability changes), drawn as a diamond in
  // the series' colour, with one legend entry.
  std::vector<PointMark> boundaries;
  std::string boundaries_label;
  std::string dashed_label;          // legend entry for a dashed segment (what dashes mean); empty: none
};

struct ContourSet {
  Grid field;                        // NaN-free; may be finer than the heatmap's grid
  std::vector<double> levels;        // empty: 7 levels spread over the field's range
  std::string label;                 // said in the subtitle
};

struct Heatmap {
  std::string title, subtitle, x_label, y_label, z_label;
  Grid field;                        // NaN cells are drawn grey ("no cell")
  bool annotate = true;              // print each cell's value in it
  std::string value_format = "%.3g"; // printf format of the annotation
  std::optional<ContourSet> contours;
};

inline constexpr int kDefaultWidthPx = 1000;
inline constexpr int kDefaultHeightPx = 680;

std::string RenderBytes(const LinePlot& plot, Device device, int width_px = kDefaultWidthPx,
                        int height_px = kDefaultHeightPx);
std::string RenderBytes(const Heatmap& plot, Device device, int width_px = kDefaultWidthPx,
                        int height_px = kDefaultHeightPx);
void Render(const LinePlot& plot, const std::string& path, int width_px = kDefaultWidthPx,
            int height_px = kDefaultHeightPx);
void Render(const Heatmap& plot, const std::string& path, int width_px = kDefaultWidthPx,
            int height_px = kDefaultHeightPx);

// Position in [0, 1] of z on the heatmap's colour map (0 = lowest colour); z clamped.
double ColourPosition(double z, double z_min, double z_max);

}  // namespace hopsweep::plot
