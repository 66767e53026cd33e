#include "client/serve/curve_thinning.h"

#include <algorithm>

namespace hopsweep::serve {

std::vector<std::size_t> ThinCurve(std::span<const double> y, std::size_t max_points) {
  const std::size_t n = y.size();
  std::vector<std::size_t> kept;
  max_points = std::max<std::size_t>(max_points, 4);
  if (n <= max_points) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  kept.push_back(0);
  const std::size_t interior = n - 2;  // samples 1 .. n-2
  const std::size_t runs = (max_points - 2) / 2;
  for (std::size_t r = 0; r < runs; ++r) {
    const std::size_t from = 1 + r * interior / runs;
    const std::size_t to = 1 + (r + 1) * interior / runs;  // exclusive
    if (from >= to) continue;
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(from);
    const auto last = y.begin() + static_cast<std::ptrdiff_t>(to);
    const auto [lo, hi] = std::minmax_element(first, last);
    const std::size_t a = static_cast<std::size_t>(lo - y.begin());
    const std::size_t b = static_cast<std::size_t>(hi - y.begin());
    kept.push_back(std::min(a, b));
    if (a != b) kept.push_back(std::max(a, b));
  }
  kept.push_back(n - 1);
  return kept;
}

}  // namespace hopsweep::serve
