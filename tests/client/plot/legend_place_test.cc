#include "client/plot/legend_place.h"

#include <gtest/gtest.h>

#include <vector>

// Where a legend goes: pure geometry in normalized viewport coordinates.

namespace hopsweep::plot {
namespace {

TEST(LegendPlace, SegmentsCrossingTouchingOrMissingABox) {
  const Box box{0.2, 0.2, 0.4, 0.4};
  EXPECT_TRUE(Intersects({0, 0.3, 1, 0.3}, box));    // straight through
  EXPECT_TRUE(Intersects({0.3, 0.3, 0.3, 0.3}, box));  // a point inside
  EXPECT_TRUE(Intersects({0.25, 0.25, 0.35, 0.35}, box));  // wholly inside
  EXPECT_TRUE(Intersects({0.1, 0.5, 0.5, 0.1}, box));  // a diagonal through a corner region
  EXPECT_FALSE(Intersects({0, 0.5, 1, 0.5}, box));   // above
  EXPECT_FALSE(Intersects({0.5, 0, 0.5, 1}, box));   // beside
  EXPECT_FALSE(Intersects({0, 0.35, 0.15, 0.9}, box));  // passes the box's corner outside it
}

TEST(LegendPlace, SpotsSitTheGapInFromTheEdges) {
  const Box tr = SpotBox(LegendSpot::kTopRight, 0.3, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(tr.u1, 0.99);
  EXPECT_DOUBLE_EQ(tr.v1, 0.99);
  EXPECT_DOUBLE_EQ(tr.u0, 0.69);
  const Box b = SpotBox(LegendSpot::kBottom, 0.3, 0.2, 0.01);
  EXPECT_DOUBLE_EQ(b.u0, 0.35);
  EXPECT_DOUBLE_EQ(b.v0, 0.01);
}

TEST(LegendPlace, FirstFreeSpotInOrder) {
  // A curve rising to the top right: the top left is free.
  const std::vector<Segment> rising = {{0, 0, 1, 1}};
  EXPECT_EQ(FreeSpot(rising, 0.3, 0.2, 0.01, 0.01), LegendSpot::kTopLeft);
  // A U rising at both ends: the top centre.
  const std::vector<Segment> u = {{0, 1, 0.5, 0}, {0.5, 0, 1, 1}};
  EXPECT_EQ(FreeSpot(u, 0.3, 0.2, 0.01, 0.01), LegendSpot::kTop);
  // Nothing drawn: the top right, as before there was placement.
  EXPECT_EQ(FreeSpot({}, 0.3, 0.2, 0.01, 0.01), LegendSpot::kTopRight);
}

TEST(LegendPlace, ShadedAreasAreDataToo) {
  EXPECT_TRUE(Overlaps({0, 0, 1, 1}, {0.2, 0.2, 0.4, 0.4}));  // one inside the other
  EXPECT_TRUE(Overlaps({0.3, 0.3, 0.5, 0.5}, {0.2, 0.2, 0.4, 0.4}));
  EXPECT_FALSE(Overlaps({0.5, 0, 1, 1}, {0.2, 0.2, 0.4, 0.4}));
  // The right half shaded, no line anywhere: the top left, not the top right over the shading.
  const std::vector<Box> right_half = {{0.5, 0, 1, 1}};
  EXPECT_EQ(FreeSpot({}, 0.3, 0.2, 0.01, 0.01, right_half), LegendSpot::kTopLeft);
  const std::vector<Box> everywhere = {{0, 0, 1, 1}};
  EXPECT_FALSE(FreeSpot({}, 0.3, 0.2, 0.01, 0.01, everywhere).has_value());
}

TEST(LegendPlace, NoSpotWhenEveryOneIsTakenOrTheLegendIsTooLarge) {
  std::vector<Segment> lines;
  for (int i = 0; i <= 10; ++i) lines.push_back({0, i / 10.0, 1, i / 10.0});  // every tenth of the height
  EXPECT_FALSE(FreeSpot(lines, 0.3, 0.2, 0.01, 0.01).has_value());
  EXPECT_FALSE(FreeSpot({}, 1.2, 0.2, 0.01, 0.01).has_value());
  // The margin counts: a line just under a top legend's box blocks it when the margin reaches it.
  const std::vector<Segment> under = {{0, 0.775, 1, 0.775}};
  EXPECT_EQ(FreeSpot(under, 0.3, 0.2, 0.01, 0.0), LegendSpot::kTopRight);
  EXPECT_EQ(FreeSpot(under, 0.3, 0.2, 0.01, 0.02), LegendSpot::kBottomRight);
}

}  // namespace
}  // namespace hopsweep::plot
