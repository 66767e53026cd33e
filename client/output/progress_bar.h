#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

// The live progress line of `run` and `watch`, on stderr: redrawn in place on a terminal,
// one line every few seconds otherwise (logs, CI).

namespace hopsweep::client {

struct ProgressLine {
  std::uint64_t done = 0;
  std::uint64_t total = 0;
  std::uint64_t failed = 0;
  double samples_per_s = 0;
  double eta_s = -1;
  std::uint32_t workers = 0;
};

class ProgressBar {
 public:
  ProgressBar();
  void Show(const ProgressLine& line, bool final = false);

 private:
  bool tty_;
  double last_print_ = -1e9;
};

std::string FormatDuration(double seconds);

}  // namespace hopsweep::client
