#pragma once

#include <optional>
#include <span>

// Where a line plot's legend goes so that it covers no data: in the first corner (or centre of
// the top or bottom edge) of the plot area where its box touches no curve, marked point, marker
// line or shaded interval, else outside, below the plot. Pure geometry in normalized viewport coordinates
// (u, v in [0, 1] across the plot area, v upward), so it is tested without drawing.

namespace hopsweep::plot {

struct Segment {
  double u0, v0, u1, v1;
};

struct Box {
  double u0, v0, u1, v1;  // u0 <= u1, v0 <= v1
};

enum class LegendSpot { kTopRight, kTopLeft, kTop, kBottomRight, kBottomLeft, kBottom };

// The box of a w x h legend at `spot`, `gap` in from the plot area's edges.
Box SpotBox(LegendSpot spot, double w, double h, double gap);

// Whether the segment crosses or lies in the box.
bool Intersects(const Segment& segment, const Box& box);

// Whether two boxes share a point.
bool Overlaps(const Box& a, const Box& b);

// The first spot, in LegendSpot order, whose box grown by `margin` on every side meets none of
// `data` and none of `areas` (filled regions: the shaded intervals); none when the legend fits
// nowhere inside (or is larger than the plot area).
std::optional<LegendSpot> FreeSpot(std::span<const Segment> data, double w, double h, double gap, double margin,
                                   std::span<const Box> areas = {});

}  // namespace hopsweep::plot
