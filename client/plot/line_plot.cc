#include <plplot.h>

#include <algorithm>
#include <cmath>

#include "client/plot/figures.h"
#include "client/plot/legend_place.h"
#include "client/plot/page.h"
#include "client/plot/plot_stream.h"

// A line plot's legend never covers its data (curves, marked points, marker lines, shaded
// intervals): its size is measured by drawing it once on a scratch page (PLplot exports no text
// metrics), then it goes in the first free spot inside the plot area (legend_place.h) or, when
// there is none, below the plot on a page made taller by its height.

namespace hopsweep::plot {
namespace {

constexpr double kGap = 0.01;           // the legend's offset from the plot area's edges, viewport units
constexpr double kLegendScale = 0.85;   // legend text height, in default character heights
constexpr double kLabelClearance = 4.6; // x label's bottom below the plot area, default character heights

struct Window {
  double x0, x1, y0, y1;
};

// The plot area in normalized page coordinates. A page taller by `below_px` for the legend keeps
// the plot area's size in pixels.
struct Viewport {
  double x0 = 0.09, x1 = 0.97, y0 = 0.11, y1 = 0.88;
};

Viewport ViewportFor(int height_px, int below_px) {
  Viewport v;
  if (below_px == 0) return v;
  const double base = height_px - below_px;
  v.y0 = (v.y0 * base + below_px) / height_px;
  v.y1 = 1 - (1 - v.y1) * base / height_px;
  return v;
}

// pllegend's arrays, one element per entry.
struct Legend {
  std::vector<PLINT> opts, line_colours, line_styles, symbol_colours, symbol_numbers, box_colours, box_patterns,
      text_colours;
  std::vector<PLFLT> line_widths, symbol_scales, box_scales, box_line_widths;
  std::vector<const char*> texts, symbols;

  void Add(PLINT opt, const std::string& text, PLINT colour, PLINT style) {
    opts.push_back(opt);
    texts.push_back(text.c_str());
    text_colours.push_back(kBlack);
    line_colours.push_back(colour);
    line_styles.push_back(style);
    line_widths.push_back(2.0);
    symbol_colours.push_back(colour);
    symbol_scales.push_back(1.0);
    symbol_numbers.push_back(1);
    symbols.push_back("●");
    box_colours.push_back(colour);
    box_patterns.push_back(0);
    box_scales.push_back(0.8);
    box_line_widths.push_back(1.0);
  }
};

constexpr const char* kBoundarySymbol = "◆";

PLINT SeriesColour(std::size_t k) { return kFirstSeries + static_cast<PLINT>(k % kSeriesColours); }
PLINT MarkerStyle(std::size_t k) { return static_cast<PLINT>(2 + k % 7); }

// The shaded intervals, the series, the marker lines and the marked points, in that order.
Legend LegendOf(const LinePlot& plot) {
  Legend legend;
  if (!plot.shaded.empty() && !plot.shaded_label.empty()) legend.Add(PL_LEGEND_COLOR_BOX, plot.shaded_label, kShade, 1);
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    legend.Add(PL_LEGEND_LINE, plot.series[k].label, SeriesColour(k), plot.series[k].dashed ? 2 : 1);
  }
  if (!plot.dashed_label.empty()) legend.Add(PL_LEGEND_LINE, plot.dashed_label, kDarkGrey, 2);
  for (std::size_t k = 0; k < plot.markers.size(); ++k) legend.Add(PL_LEGEND_LINE, plot.markers[k].label, kDarkGrey, MarkerStyle(k));
  if (!plot.points.empty() && !plot.points_label.empty()) legend.Add(PL_LEGEND_SYMBOL, plot.points_label, kBlack, 1);
  if (!plot.boundaries.empty() && !plot.boundaries_label.empty()) {
    legend.Add(PL_LEGEND_SYMBOL, plot.boundaries_label, kBlack, 1);
    legend.symbols.back() = kBoundarySymbol;
  }
  return legend;
}

// Draws the legend at a pllegend position; returns its width and height in viewport units.
std::pair<double, double> DrawLegend(const Legend& l, PLINT position, double x, double y) {
  PLFLT width = 0, height = 0;
  plschr(0, kLegendScale);
  pllegend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position, x, y, 0.06, kWhite, kBlack, 1,
           0, 0, static_cast<PLINT>(l.opts.size()), l.opts.data(), 1.0, kLegendScale, 1.8, 0.0,
           l.text_colours.data(), l.texts.data(), l.box_colours.data(), l.box_patterns.data(), l.box_scales.data(),
           l.box_line_widths.data(), l.line_colours.data(), l.line_styles.data(), l.line_widths.data(),
           l.symbol_colours.data(), l.symbol_scales.data(), l.symbol_numbers.data(), l.symbols.data());
  plschr(0, 1.0);
  return {width, height};
}

PLINT PositionOf(LegendSpot spot) {
  switch (spot) {
    case LegendSpot::kTopRight: return PL_POSITION_TOP | PL_POSITION_RIGHT;
    case LegendSpot::kTopLeft: return PL_POSITION_TOP | PL_POSITION_LEFT;
    case LegendSpot::kTop: return PL_POSITION_TOP;
    case LegendSpot::kBottomRight: return PL_POSITION_BOTTOM | PL_POSITION_RIGHT;
    case LegendSpot::kBottomLeft: return PL_POSITION_BOTTOM | PL_POSITION_LEFT;
    case LegendSpot::kBottom: return PL_POSITION_BOTTOM;
  }
  return PL_POSITION_TOP | PL_POSITION_RIGHT;
}

// What a measurement of the legend on the real page gives: its size, and a character's height.
struct LegendSize {
  double width = 0, height = 0;  // viewport units
  double char_px = 0;            // default character height, pixels
};

// The default character height, in pixels on a page height_px tall.
double CharacterPixels(int height_px) {
  PLFLT def_mm = 0, ht_mm = 0, xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  plgchr(&def_mm, &ht_mm);
  plgspa(&xmin, &xmax, &ymin, &ymax);
  return def_mm * height_px / (ymax - ymin);
}

void SetCharacterPixels(double px, int height_px) {
  PLFLT xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  plgspa(&xmin, &xmax, &ymin, &ymax);
  plschr(px * (ymax - ymin) / height_px, 1.0);
}

// Measured on a page of its own, drawn in memory and dropped.
LegendSize MeasureLegend(const Legend& legend, Device device, int width_px, int height_px) {
  LegendSize size;
  PlotStream stream(device, width_px, height_px);
  stream.Use();
  const Viewport v;
  plvpor(v.x0, v.x1, v.y0, v.y1);
  plwind(0, 1, 0, 1);
  size.char_px = CharacterPixels(height_px);
  std::tie(size.width, size.height) = DrawLegend(legend, PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT, kGap, kGap);
  return size;
}

// What the legend must not cover, in normalized viewport coordinates: every curve, the marker
// lines, and each marked point as a square of half-width (du, dv).
std::vector<Segment> DataSegments(const LinePlot& plot, const Window& w, double du, double dv) {
  auto u = [&](double x) { return (x - w.x0) / (w.x1 - w.x0); };
  auto v = [&](double y) { return (y - w.y0) / (w.y1 - w.y0); };
  std::vector<Segment> out;
  for (const Series& s : plot.series) {
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) out.push_back({u(s.x[i]), v(s.y[i]), u(s.x[i + 1]), v(s.y[i + 1])});
    if (s.x.size() == 1) out.push_back({u(s.x[0]), v(s.y[0]), u(s.x[0]), v(s.y[0])});
  }
  for (const VerticalLine& m : plot.markers) out.push_back({u(m.x), 0, u(m.x), 1});
  std::vector<PointMark> marks = plot.points;
  marks.insert(marks.end(), plot.boundaries.begin(), plot.boundaries.end());
  for (const PointMark& p : marks) {
    const double pu = u(p.x), pv = v(p.y);
    out.push_back({pu - du, pv - dv, pu + du, pv - dv});
    out.push_back({pu + du, pv - dv, pu + du, pv + dv});
    out.push_back({pu + du, pv + dv, pu - du, pv + dv});
    out.push_back({pu - du, pv + dv, pu - du, pv - dv});
    out.push_back({pu - du, pv - dv, pu + du, pv + dv});
  }
  return out;
}

// The shaded intervals as drawn (clipped to the window), in normalized viewport coordinates: the
// legend's white background would hide them as it would a curve.
std::vector<Box> ShadedAreas(const LinePlot& plot, const Window& w) {
  std::vector<Box> out;
  for (const Interval& i : plot.shaded) {
    const double from = std::max(i.from, w.x0), to = std::min(i.to, w.x1);
    if (from < to) out.push_back({(from - w.x0) / (w.x1 - w.x0), 0, (to - w.x0) / (w.x1 - w.x0), 1});
  }
  return out;
}

void DrawData(const LinePlot& plot, const Window& w) {
  plcol0(kShade);
  for (const Interval& i : plot.shaded) FillRect(std::max(i.from, w.x0), std::min(i.to, w.x1), w.y0, w.y1);
  plcol0(kLightGrey);
  plbox("g", 0, 0, "g", 0, 0);
  plcol0(kBlack);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  Titles(plot.title, plot.subtitle, plot.x_label, plot.y_label);
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    plcol0(SeriesColour(k));
    plwidth(2.0);
    if (s.segment_dashed.empty()) {
      pllsty(s.dashed ? 2 : 1);
      plline(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
      continue;
    }
    // Runs of segments of one style, each drawn as one line so dashes flow along it.
    for (std::size_t begin = 0; begin < s.segment_dashed.size();) {
      std::size_t end = begin + 1;
      while (end < s.segment_dashed.size() && s.segment_dashed[end] == s.segment_dashed[begin]) ++end;
      pllsty(s.segment_dashed[begin] ? 2 : 1);
      plline(static_cast<PLINT>(end - begin + 1), s.x.data() + begin, s.y.data() + begin);
      begin = end;
    }
  }
  plwidth(1.5);
  for (std::size_t k = 0; k < plot.markers.size(); ++k) {
    plcol0(kDarkGrey);
    pllsty(MarkerStyle(k));
    pljoin(plot.markers[k].x, w.y0, plot.markers[k].x, w.y1);
  }
  pllsty(1);
  plwidth(1.0);
  for (const PointMark& p : plot.points) {
    PLFLT x = p.x, y = p.y;
    plcol0(SeriesColour(p.series));
    plstring(1, &x, &y, "●");
  }
  for (const PointMark& p : plot.boundaries) {
    PLFLT x = p.x, y = p.y;
    plcol0(SeriesColour(p.series));
    plstring(1, &x, &y, kBoundarySymbol);
  }
}

Window WindowOf(const LinePlot& plot) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const Series& s : plot.series) {
    if (s.x.size() != s.y.size()) throw PlotError("series '" + s.label + "': x and y differ in length");
    if (!s.segment_dashed.empty() && s.segment_dashed.size() + 1 != s.x.size()) {
      throw PlotError("series '" + s.label + "': segment styles do not match its points");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  }
  if (!(x_lo <= x_hi)) throw PlotError("line plot '" + plot.title + "': no finite point");
  const auto [x0, x1] = Padded(x_lo, x_hi, 0.02);
  const auto [y0, y1] = Padded(y_lo, y_hi, 0.05);
  return {x0, x1, y0, y1};
}

}  // namespace

std::string RenderBytes(const LinePlot& plot, Device device, int width_px, int height_px) {
  if (plot.series.empty()) throw PlotError("line plot '" + plot.title + "': no series");
  const Window w = WindowOf(plot);
  const Legend legend = LegendOf(plot);
  const LegendSize size = MeasureLegend(legend, device, width_px, height_px);
  const Viewport v;
  const double area_w_px = (v.x1 - v.x0) * width_px, area_h_px = (v.y1 - v.y0) * height_px;
  // The filled circle of a marked point is about half a character across; keep a third of a
  // character between the legend's box and anything drawn.
  const double mark_px = 0.5 * size.char_px;
  const std::vector<Segment> data = DataSegments(plot, w, mark_px / area_w_px, mark_px / area_h_px);
  const std::optional<LegendSpot> spot =
      FreeSpot(data, size.width, size.height, kGap, size.char_px / 3 / area_h_px, ShadedAreas(plot, w));
  // None inside: below the plot, under the x axis' label (in the page's bottom margin), on a
  // page taller by the legend and half a character.
  const int below_px = spot ? 0 : static_cast<int>(std::ceil(size.height * area_h_px + 0.5 * size.char_px));
  return RenderToBytes(device, width_px, height_px + below_px, [&] {
    // PLplot sizes text by the page's smaller side: keep the characters as on the measured page.
    if (below_px > 0) SetCharacterPixels(size.char_px, height_px + below_px);
    const Viewport page = ViewportFor(height_px + below_px, below_px);
    plvpor(page.x0, page.x1, page.y0, page.y1);
    plwind(w.x0, w.x1, w.y0, w.y1);
    DrawData(plot, w);
    if (spot) DrawLegend(legend, PL_POSITION_INSIDE | PositionOf(*spot), *spot == LegendSpot::kTop || *spot == LegendSpot::kBottom ? 0 : kGap, kGap);
    else DrawLegend(legend, PL_POSITION_OUTSIDE | PL_POSITION_BOTTOM, 0, kLabelClearance * size.char_px / area_h_px);
  });
}

void Render(const LinePlot& plot, const std::string& path, int width_px, int height_px) {
  WriteFigureFile(path, [&](Device device) { return RenderBytes(plot, device, width_px, height_px); });
}

}  // namespace hopsweep::plot
