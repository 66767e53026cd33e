#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "client/plot/figures.h"
#include "client/plot/page.h"
#include "client/plot/plot_stream.h"

namespace hopsweep::plot {
namespace {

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

std::string RenderBytes(const Heatmap& plot, Device device, int width_px, int height_px) {
  const Grid& f = plot.field;
  if (f.x.empty() || f.y.empty() || f.z.size() != f.x.size() * f.y.size()) {
    throw PlotError("heatmap '" + plot.title + "': empty or inconsistent grid");
  }
  const auto range = FiniteRange(f.z);
  if (!range) throw PlotError("heatmap '" + plot.title + "': no finite value");
  auto [z_min, z_max] = *range;
  if (!(z_max > z_min)) std::tie(z_min, z_max) = Padded(z_min, z_max, 0.0);
  const std::vector<double> ex = CellEdges(f.x), ey = CellEdges(f.y);
  return RenderToBytes(device, width_px, height_px, [&, z_min = z_min, z_max = z_max] {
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

void Render(const Heatmap& plot, const std::string& path, int width_px, int height_px) {
  WriteFigureFile(path, [&](Device device) { return RenderBytes(plot, device, width_px, height_px); });
}

}  // namespace hopsweep::plot
