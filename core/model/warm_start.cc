#include "core/model/warm_start.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace hopsweep::model {
namespace {


// The remembered keys nearest `key`, nearest first (at most `count`).
template <typename Map>
std::vector<typename Map::const_iterator> Nearest(const Map& solved, double key, int count) {
  std::vector<typename Map::const_iterator> nearest;
  auto above = solved.lower_bound(key);
  auto below = above;
  while (static_cast<int>(nearest.size()) < count) {
    const bool has_above = above != solved.end();
    const bool has_below = below != solved.begin();
    if (!has_above && !has_below) break;
    if (has_above && (!has_below || above->first - key <= key - std::prev(below)->first)) {
      nearest.push_back(above++);
    } else {
      nearest.push_back(--below);
    }
  }
  return nearest;
}

}  // namespace

void WarmStart::Remember(double key, double apex_speed_m_per_s, double measured_curvature) {
  solved_[key] = Solved{apex_speed_m_per_s, measured_curvature};
}

std::optional<GaitGuess> WarmStart::Guess(double key) const {
  const auto nearest = Nearest(solved_, key, std::max(kWarmStartPoints, kCurvatureReach));
  if (nearest.empty()) return std::nullopt;
  // Newton's form of the polynomial through the nearest points, one degree at a time, nearest
  // first; a degree is kept only while its term shrinks. On an evenly spaced line the terms fall
  // geometrically up to the quintic; points clustered far from `key` (a root finder's last
  // iterates) make the higher terms grow, and the prediction stops at the line they give.
  const std::size_t points = std::min<std::size_t>(kWarmStartPoints, nearest.size());
  double divided[kWarmStartPoints] = {};
  for (std::size_t i = 0; i < points; ++i) divided[i] = nearest[i]->second.apex_speed_m_per_s;
  double speed = divided[0];
  double product = 1.0;       // (key - x_0) ... (key - x_{k-1})
  double last_term = 0.0;
  for (std::size_t k = 1; k < points; ++k) {
    for (std::size_t i = points - 1; i >= k; --i) {
      divided[i] = (divided[i] - divided[i - 1]) / (nearest[i]->first - nearest[i - k]->first);
    }
    product *= key - nearest[k - 1]->first;
    const double term = divided[k] * product;
    if (!std::isfinite(term) || (k > 1 && std::abs(term) >= std::abs(last_term))) break;
    speed += term;
    last_term = term;
  }
  // Extrapolated far beyond its points even a line can leave the speeds a gait has: the
  // nearest gait's speed then.
  if (!(speed > 0.0)) speed = nearest.front()->second.apex_speed_m_per_s;
  GaitGuess guess(speed);
  for (std::size_t i = 0; i < nearest.size() && static_cast<int>(i) < kCurvatureReach; ++i) {
    if (nearest[i]->second.measured_curvature > 0.0) {
      guess.curvature_rad_s2_per_m2 = nearest[i]->second.measured_curvature;
      break;
    }
  }
  return guess;
}

}  // namespace hopsweep::model
