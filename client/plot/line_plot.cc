#include <plplot.h>

#include <algorithm>
#include <cmath>

#include "client/plot/figures.h"
#include "client/plot/page.h"
#include "client/plot/plot_stream.h"

namespace hopsweep::plot {

void Render(const LinePlot& plot, const std::string& path, int width_px, int height_px) {
  if (plot.series.empty()) throw PlotError("line plot '" + plot.title + "': no series");
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const Series& s : plot.series) {
    if (s.x.size() != s.y.size()) throw PlotError("series '" + s.label + "': x and y differ in length");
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
  RenderToFile(path, width_px, height_px, [&, x0 = x0, x1 = x1, y0 = y0, y1 = y1] {
    plvpor(0.09, 0.97, 0.11, 0.88);
    plwind(x0, x1, y0, y1);
    plcol0(kShade);
    for (const Interval& i : plot.shaded) FillRect(std::max(i.from, x0), std::min(i.to, x1), y0, y1);
    plcol0(kLightGrey);
    plbox("g", 0, 0, "g", 0, 0);
    plcol0(kBlack);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    Titles(plot.title, plot.subtitle, plot.x_label, plot.y_label);

    // Legend entries, filled as things are drawn.
    std::vector<PLINT> opts, line_colours, line_styles, symbol_colours, symbol_numbers, box_colours,
        box_patterns, text_colours;
    std::vector<PLFLT> line_widths, symbol_scales, box_scales, box_line_widths;
    std::vector<const char*> texts, symbols;
    auto entry = [&](PLINT opt, const std::string& text, PLINT colour, PLINT style) {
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
    };
    if (!plot.shaded.empty() && !plot.shaded_label.empty()) entry(PL_LEGEND_COLOR_BOX, plot.shaded_label, kShade, 1);
    for (std::size_t k = 0; k < plot.series.size(); ++k) {
      const Series& s = plot.series[k];
      const PLINT colour = kFirstSeries + static_cast<PLINT>(k % kSeriesColours);
      plcol0(colour);
      plwidth(2.0);
      pllsty(s.dashed ? 2 : 1);
      plline(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
      entry(PL_LEGEND_LINE, s.label, colour, s.dashed ? 2 : 1);
    }
    plwidth(1.5);
    for (std::size_t k = 0; k < plot.markers.size(); ++k) {
      const PLINT style = static_cast<PLINT>(2 + k % 7);
      plcol0(kDarkGrey);
      pllsty(style);
      pljoin(plot.markers[k].x, y0, plot.markers[k].x, y1);
      entry(PL_LEGEND_LINE, plot.markers[k].label, kDarkGrey, style);
    }
    pllsty(1);
    plwidth(1.0);
    for (const PointMark& p : plot.points) {
      PLFLT x = p.x, y = p.y;
      plcol0(kFirstSeries + static_cast<PLINT>(p.series % kSeriesColours));
      plstring(1, &x, &y, "●");
    }
    if (!plot.points.empty() && !plot.points_label.empty()) entry(PL_LEGEND_SYMBOL, plot.points_label, kBlack, 1);
    PLFLT legend_width = 0, legend_height = 0;
    plschr(0, 0.85);
    pllegend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT, 0.01, 0.01, 0.06, kWhite,
             kBlack, 1, 0, 0, static_cast<PLINT>(opts.size()), opts.data(), 1.0, 0.85, 1.8, 0.0,
             text_colours.data(), texts.data(), box_colours.data(), box_patterns.data(),
             box_scales.data(), box_line_widths.data(), line_colours.data(), line_styles.data(),
             line_widths.data(), symbol_colours.data(), symbol_scales.data(),
             symbol_numbers.data(), symbols.data());
    plschr(0, 1.0);
  });
}

}  // namespace hopsweep::plot
