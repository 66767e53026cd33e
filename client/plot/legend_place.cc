#include "client/plot/legend_place.h"

#include <algorithm>
#include <array>

namespace hopsweep::plot {

Box SpotBox(LegendSpot spot, double w, double h, double gap) {
  const bool top = spot == LegendSpot::kTopRight || spot == LegendSpot::kTopLeft || spot == LegendSpot::kTop;
  const double v0 = top ? 1 - gap - h : gap;
  double u0 = 0.5 - w / 2;  // the centred spots
  if (spot == LegendSpot::kTopRight || spot == LegendSpot::kBottomRight) u0 = 1 - gap - w;
  if (spot == LegendSpot::kTopLeft || spot == LegendSpot::kBottomLeft) u0 = gap;
  return {u0, v0, u0 + w, v0 + h};
}

bool Intersects(const Segment& s, const Box& b) {
  // Liang-Barsky: clip the segment's parameter range [0, 1] against the four edges.
  double t0 = 0, t1 = 1;
  const double du = s.u1 - s.u0, dv = s.v1 - s.v0;
  const std::array<std::pair<double, double>, 4> edges = {{
      {-du, s.u0 - b.u0}, {du, b.u1 - s.u0}, {-dv, s.v0 - b.v0}, {dv, b.v1 - s.v0}}};
  for (const auto& [p, q] : edges) {
    if (p == 0) {
      if (q < 0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q / p;
    if (p < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

bool Overlaps(const Box& a, const Box& b) { return a.u0 <= b.u1 && b.u0 <= a.u1 && a.v0 <= b.v1 && b.v0 <= a.v1; }

std::optional<LegendSpot> FreeSpot(std::span<const Segment> data, double w, double h, double gap, double margin,
                                   std::span<const Box> areas) {
  if (w + 2 * gap > 1 || h + 2 * gap > 1) return std::nullopt;
  for (LegendSpot spot : {LegendSpot::kTopRight, LegendSpot::kTopLeft, LegendSpot::kTop, LegendSpot::kBottomRight,
                          LegendSpot::kBottomLeft, LegendSpot::kBottom}) {
    Box box = SpotBox(spot, w, h, gap);
    box = {box.u0 - margin, box.v0 - margin, box.u1 + margin, box.v1 + margin};
    if (std::none_of(data.begin(), data.end(), [&](const Segment& s) { return Intersects(s, box); }) &&
        std::none_of(areas.begin(), areas.end(), [&](const Box& a) { return Overlaps(a, box); })) {
      return spot;
    }
  }
  return std::nullopt;
}

}  // namespace hopsweep::plot
