#include "client/output/progress_bar.h"

#include <chrono>
#include <cmath>
#include <unistd.h>

namespace hopsweep::client {

std::string FormatDuration(double s) {
  if (s < 0 || !std::isfinite(s)) return "?";
  char buffer[32];
  if (s < 60) std::snprintf(buffer, sizeof buffer, "%.0f s", s);
  else if (s < 3600) std::snprintf(buffer, sizeof buffer, "%.0f min %02.0f s", std::floor(s / 60), std::fmod(s, 60));
  else std::snprintf(buffer, sizeof buffer, "%.1f h", s / 3600);
  return buffer;
}

ProgressBar::ProgressBar() : tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressBar::Show(const ProgressLine& p, bool final) {
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  // A terminal is redrawn at most 10 times a second, a log written every 2 s.
  if (!final && now - last_print_ < (tty_ ? 0.1 : 2.0)) return;
  last_print_ = now;
  constexpr int kWidth = 30;
  const double fraction = p.total ? static_cast<double>(p.done) / static_cast<double>(p.total) : 0.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "%s[%s] %llu/%llu %5.1f%%  %.0f samples/s  ETA %s  workers %u  failed %llu%s",
               tty_ ? "\r" : "", bar.c_str(), static_cast<unsigned long long>(p.done),
               static_cast<unsigned long long>(p.total), 100.0 * fraction, p.samples_per_s,
               final ? "0 s" : FormatDuration(p.eta_s).c_str(), p.workers,
               static_cast<unsigned long long>(p.failed), tty_ && !final ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace hopsweep::client
