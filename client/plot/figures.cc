#include "client/plot/figures.h"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "client/plot/plot_stream.h"

namespace hopsweep::plot {
namespace {

// Colour map 0 indices (plot_stream.cc sets the palette).
constexpr PLINT kWhite = 0, kBlack = 1, kFirstSeries = 2, kSeriesColours = 10, kShade = 12,
                kLightGrey = 13, kDarkGrey = 14, kContour = 5;  // contours: red

// Writes to a temporary file beside `path`, renamed into place once PLplot has closed it.
void RenderToFile(const std::string& path, int width_px, int height_px,
                  const std::function<void()>& draw) {
  const std::optional<Device> device = DeviceForPath(path);
  if (!device) throw PlotError("plot file " + path + ": the name must end in .png or .svg");
  const std::string partial = path + ".partial";
  try {
    PlotStream stream(partial, *device, width_px, height_px);
    stream.Use();
    draw();
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
  std::filesystem::rename(partial, path);
}

void Titles(const std::string& title, const std::string& subtitle, const std::string& x_label,
            const std::string& y_label) {
  plcol0(kBlack);
  plschr(0, 1.0);
  plmtex("b", 3.0, 0.5, 0.5, x_label.c_str());
  plmtex("l", 4.2, 0.5, 0.5, y_label.c_str());
  plschr(0, 1.15);
  plmtex("t", subtitle.empty() ? 1.2 : 2.6, 0.5, 0.5, title.c_str());
  if (!subtitle.empty()) {
    plschr(0, 0.8);
    plmtex("t", 1.0, 0.5, 0.5, subtitle.c_str());
  }
  plschr(0, 1.0);
}

void FillRect(double x0, double x1, double y0, double y1) {
  PLFLT xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
  plfill(4, xs, ys);
}

std::pair<double, double> Padded(double lo, double hi, double fraction) {
  if (hi <= lo) {
    const double pad = lo == 0.0 ? 0.5 : 0.05 * std::abs(lo);
    return {lo - pad, hi + pad};
  }
  return {lo - fraction * (hi - lo), hi + fraction * (hi - lo)};
}

// Rows of a row-major nx x ny array as the pointer-to-rows matrix PLplot takes.
std::vector<PLFLT*> Rows(std::vector<double>& data, std::size_t nx, std::size_t ny) {
  std::vector<PLFLT*> rows(nx);
  for (std::size_t i = 0; i < nx; ++i) rows[i] = data.data() + i * ny;
  return rows;
}

// pltr2 coordinates: xg(i, j) = xs[i], yg(i, j) = ys[j].
struct Coordinates {
  std::vector<double> xg, yg;
  std::vector<PLFLT*> xrows, yrows;
  PLcGrid2 grid{};
  Coordinates(const std::vector<double>& xs, const std::vector<double>& ys) {
    const std::size_t nx = xs.size(), ny = ys.size();
    xg.resize(nx * ny);
    yg.resize(nx * ny);
    for (std::size_t i = 0; i < nx; ++i) {
      for (std::size_t j = 0; j < ny; ++j) {
        xg[i * ny + j] = xs[i];
        yg[i * ny + j] = ys[j];
      }
    }
    xrows = Rows(xg, nx, ny);
    yrows = Rows(yg, nx, ny);
    grid.xg = xrows.data();
    grid.yg = yrows.data();
    grid.zg = nullptr;
    grid.nx = static_cast<PLINT>(nx);
    grid.ny = static_cast<PLINT>(ny);
  }
};

// Colour map 1: viridis (dark purple at the minimum, yellow at the maximum).
void Viridis() {
  PLFLT pos[5] = {0.0, 0.25, 0.5, 0.75, 1.0};
  PLFLT r[5] = {68 / 255., 59 / 255., 33 / 255., 94 / 255., 253 / 255.};
  PLFLT g[5] = {1 / 255., 82 / 255., 145 / 255., 201 / 255., 231 / 255.};
  PLFLT b[5] = {84 / 255., 139 / 255., 140 / 255., 98 / 255., 37 / 255.};
  plscmap1n(256);
  plscmap1l(1, 5, pos, r, g, b, nullptr);
}

void DrawContours(const ContourSet& set) {
  const Grid& f = set.field;
  if (f.x.size() < 2 || f.y.size() < 2) return;
  std::vector<double> levels = set.levels;
  const auto range = FiniteRange(f.z);
  if (!range) return;
  if (levels.empty()) {
    for (int l = 1; l <= 7; ++l) levels.push_back(range->first + (range->second - range->first) * l / 8.0);
  }
  std::vector<double> z = f.z;
  std::vector<PLFLT*> rows = Rows(z, f.x.size(), f.y.size());
  Coordinates coordinates(f.x, f.y);
  plcol0(kContour);
  plwidth(1.8);
  pl_setcontlabelformat(4, 3);
  pl_setcontlabelparam(0.008, 0.6, 0.35, 1);
  plcont(rows.data(), static_cast<PLINT>(f.x.size()), static_cast<PLINT>(f.y.size()), 1,
         static_cast<PLINT>(f.x.size()), 1, static_cast<PLINT>(f.y.size()), levels.data(),
         static_cast<PLINT>(levels.size()), pltr2, &coordinates.grid);
  pl_setcontlabelparam(0.008, 0.45, 0.35, 0);
  plwidth(1.0);
}

void ColourBar(double z_min, double z_max, const std::string& label) {
  PLFLT width = 0, height = 0;
  PLINT label_opts[1] = {PL_COLORBAR_LABEL_RIGHT};
  const char* labels[1] = {label.c_str()};
  const char* axis_opts[1] = {"bcvtm"};
  PLFLT ticks[1] = {0.0};
  PLINT sub_ticks[1] = {0};
  PLINT n_values[1] = {2};
  PLFLT values_row[2] = {z_min, z_max};
  const PLFLT* values[1] = {values_row};
  plcol0(kBlack);
  plschr(0, 0.85);
  plcolorbar(&width, &height, PL_COLORBAR_GRADIENT,
             PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.02, 0.0, 0.03, 1.0,
             kWhite, kBlack, 1, 0.0, 0.0, kBlack, 1.0, 1, label_opts, labels, 1, axis_opts, ticks,
             sub_ticks, n_values, values);
  plschr(0, 1.0);
}

}  // namespace

double ColourPosition(double z, double z_min, double z_max) {
  if (!(z_max > z_min)) return 0.5;
  return std::clamp((z - z_min) / (z_max - z_min), 0.0, 1.0);
}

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

void Render(const Heatmap& plot, const std::string& path, int width_px, int height_px) {
  const Grid& f = plot.field;
  if (f.x.empty() || f.y.empty() || f.z.size() != f.x.size() * f.y.size()) {
    throw PlotError("heatmap '" + plot.title + "': empty or inconsistent grid");
  }
  const auto range = FiniteRange(f.z);
  if (!range) throw PlotError("heatmap '" + plot.title + "': no finite value");
  auto [z_min, z_max] = *range;
  if (!(z_max > z_min)) std::tie(z_min, z_max) = Padded(z_min, z_max, 0.0);
  const std::vector<double> ex = CellEdges(f.x), ey = CellEdges(f.y);
  RenderToFile(path, width_px, height_px, [&, z_min = z_min, z_max = z_max] {
    Viridis();
    plvpor(0.1, 0.80, 0.11, 0.88);
    plwind(ex.front(), ex.back(), ey.front(), ey.back());
    plcol0(kLightGrey);  // cells without a value stay this colour
    FillRect(ex.front(), ex.back(), ey.front(), ey.back());
    // Missing cells get a value below valuemin, which plimagefr leaves undrawn.
    const double missing = z_min - 1.0 - (z_max - z_min);
    std::vector<double> image = f.z;
    for (double& v : image) if (!std::isfinite(v)) v = missing;
    std::vector<PLFLT*> rows = Rows(image, f.x.size(), f.y.size());
    Coordinates corners(ex, ey);  // plimagefr maps cell corner (i, j) through pltr2
    plimagefr(rows.data(), static_cast<PLINT>(f.x.size()), static_cast<PLINT>(f.y.size()),
              ex.front(), ex.back(), ey.front(), ey.back(), z_min, z_max, z_min, z_max, pltr2,
              &corners.grid);
    if (plot.contours) DrawContours(*plot.contours);
    if (plot.annotate) {
      plschr(0, 0.8);
      for (std::size_t i = 0; i < f.x.size(); ++i) {
        for (std::size_t j = 0; j < f.y.size(); ++j) {
          const double z = f.at(i, j);
          if (!std::isfinite(z)) continue;
          char text[64];
          std::snprintf(text, sizeof text, plot.value_format.c_str(), z);
          plcol0(ColourPosition(z, z_min, z_max) > 0.6 ? kBlack : kWhite);
          plptex(f.x[i], f.y[j], 1.0, 0.0, 0.5, text);
        }
      }
      plschr(0, 1.0);
    }
    plcol0(kBlack);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    Titles(plot.title, plot.subtitle, plot.x_label, plot.y_label);
    ColourBar(z_min, z_max, plot.z_label);
  });
}

}  // namespace hopsweep::plot
