#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "client/plot/plot_error.h"

// One PLplot output stream, owned: created with plmkstrm, ended with plend1, so several plots can
// be made, one after another or interleaved, in one process. It draws into memory (a FILE* from
// open_memstream, which PLplot closes in plend1): no file is written, Finish() hands the bytes
// over. Every drawing call on the stream goes through Use(), which makes it current.

namespace hopsweep::plot {

enum class Device { kPng, kSvg };

// The device for a file name by its extension, ".png" or ".svg" (any case); nullopt otherwise.
std::optional<Device> DeviceForPath(const std::string& path);

class PlotStream {
 public:
  // Starts a page of width x height pixels (PNG) or points (SVG) with a white background.
  PlotStream(Device device, int width_px, int height_px);
  ~PlotStream();  // ends the stream if Finish() did not; what it drew is dropped
  PlotStream(const PlotStream&) = delete;
  PlotStream& operator=(const PlotStream&) = delete;

  // Makes this the current PLplot stream; call before any pl* drawing function.
  void Use() const;

  // Ends the stream (PLplot writes the whole PNG or SVG as it closes it) and returns its bytes.
  std::string Finish();

 private:
  void End();

  int id_ = -1;
  bool ended_ = false;
  char* bytes_ = nullptr;  // open_memstream's buffer: valid once PLplot has closed the stream
  std::size_t size_ = 0;
};

}  // namespace hopsweep::plot
