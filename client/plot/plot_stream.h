#pragma once

#include <optional>
#include <string>

#include "client/plot/plot_error.h"

// One PLplot output stream, owned: created with plmkstrm, ended with plend1 (which writes and
// closes its file), so several plots can be made, one after another or interleaved, in one
// process. Every drawing call on the stream goes through Use(), which makes it current.

namespace hopsweep::plot {

enum class Device { kPng, kSvg };

// The device for a file name by its extension, ".png" or ".svg" (any case); nullopt otherwise.
std::optional<Device> DeviceForPath(const std::string& path);

class PlotStream {
 public:
  // Opens `path` for writing (throws PlotError if it cannot be created) and starts a page of
  // width x height pixels (PNG) or points (SVG) with a white background.
  PlotStream(const std::string& path, Device device, int width_px, int height_px);
  ~PlotStream();
  PlotStream(const PlotStream&) = delete;
  PlotStream& operator=(const PlotStream&) = delete;

  // Makes this the current PLplot stream; call before any pl* drawing function.
  void Use() const;

 private:
  int id_ = -1;
};

}  // namespace hopsweep::plot
