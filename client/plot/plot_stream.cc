#include "client/plot/plot_stream.h"

#include <plplot.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

namespace hopsweep::plot {
namespace {

// Colour map 0: background, axes/text, then the series palette (Tableau 10) and the greys used
// for shading and missing data. figures.cc refers to these by index.
constexpr std::array<std::array<int, 3>, 16> kPalette = {{
    {255, 255, 255}, {0, 0, 0},       {31, 119, 180},  {255, 127, 14},
    {44, 160, 44},   {214, 39, 40},   {148, 103, 189}, {140, 86, 75},
    {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
    {255, 214, 214}, {215, 215, 215}, {90, 90, 90},    {255, 255, 255},
}};

}  // namespace

std::optional<Device> DeviceForPath(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "png") return Device::kPng;
  if (ext == "svg") return Device::kSvg;
  return std::nullopt;
}

PlotStream::PlotStream(const std::string& path, Device device, int width_px, int height_px) {
  // PLplot aborts the process on a file it cannot open; check first, as a typed error.
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fclose(f);
  } else {
    throw PlotError("cannot write plot file " + path);
  }
  PLINT id = 0;
  plmkstrm(&id);  // creates the stream and makes it current
  id_ = id;
  plsdev(device == Device::kPng ? "pngcairo" : "svgcairo");
  plsfnam(path.c_str());
  plspage(0, 0, width_px, height_px, 0, 0);
  std::array<PLINT, kPalette.size()> r{}, g{}, b{};
  for (std::size_t i = 0; i < kPalette.size(); ++i) {
    r[i] = kPalette[i][0];
    g[i] = kPalette[i][1];
    b[i] = kPalette[i][2];
  }
  plscmap0(r.data(), g.data(), b.data(), static_cast<PLINT>(kPalette.size()));
  plinit();
  pladv(0);
}

PlotStream::~PlotStream() {
  Use();
  plend1();
}

void PlotStream::Use() const { plsstrm(id_); }

}  // namespace hopsweep::plot
