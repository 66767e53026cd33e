#include "client/plot/page.h"

#include <filesystem>
#include <fstream>

#include "client/plot/plot_stream.h"
#include "client/plot/text_fit.h"

namespace hopsweep::plot {

std::string RenderToBytes(Device device, int width_px, int height_px, const std::function<void()>& draw) {
  PlotStream stream(device, width_px, height_px);
  stream.Use();
  draw();
  return stream.Finish();
}

void WriteFigureFile(const std::string& path, const std::function<std::string(Device)>& render) {
  const std::optional<Device> device = DeviceForPath(path);
  if (!device) throw PlotError("plot file " + path + ": the name must end in .png or .svg");
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out) throw PlotError("cannot write plot file " + path);
    try {
      const std::string bytes = render(*device);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      out.close();
      if (!out) throw PlotError("cannot write plot file " + path);
    } catch (...) {
      out.close();
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw;
    }
  }
  std::filesystem::rename(partial, path);
}

namespace {

// Characters at `scale`, or smaller when `text` would run off the page (centred titles may use
// the margins: the page's width less 2 % each side).
void FittedChars(const std::string& text, double scale) {
  plschr(0, scale);
  PLFLT default_mm = 0, height_mm = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgchr(&default_mm, &height_mm);
  plgspa(&x0, &x1, &y0, &y1);
  plschr(0, FittedScale(text, scale, height_mm, 0.96 * (x1 - x0)));
}

}  // namespace

void Titles(const std::string& title, const std::string& subtitle, const std::string& x_label,
            const std::string& y_label) {
  plcol0(kBlack);
  plschr(0, 1.0);
  plmtex("b", 3.0, 0.5, 0.5, x_label.c_str());
  plmtex("l", 4.2, 0.5, 0.5, y_label.c_str());
  FittedChars(title, 1.15);
  plmtex("t", subtitle.empty() ? 1.2 : 2.6, 0.5, 0.5, title.c_str());
  if (!subtitle.empty()) {
    FittedChars(subtitle, 0.8);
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

}  // namespace hopsweep::plot
