#include "client/plot/plot_stream.h"

#include <plplot.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>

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

PlotStream::PlotStream(Device device, int width_px, int height_px) {
  std::FILE* memory = open_memstream(&bytes_, &size_);
  if (!memory) throw PlotError("cannot open a memory stream for a plot");
  PLINT id = 0;
  plmkstrm(&id);  // creates the stream and makes it current
  id_ = id;
  plsdev(device == Device::kPng ? "pngcairo" : "svgcairo");
  plsfile(memory);  // closed by plend1 (plCloseFile), which fills bytes_ and size_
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
  End();
  std::free(bytes_);
}

void PlotStream::End() {
  if (ended_) return;
  ended_ = true;
  Use();
  plend1();
}

std::string PlotStream::Finish() {
  End();
  return bytes_ ? std::string(bytes_, size_) : std::string();
}

void PlotStream::Use() const { plsstrm(id_); }

}  // namespace hopsweep::plot
