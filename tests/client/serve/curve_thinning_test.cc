#include "client/serve/curve_thinning.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hopsweep::serve {
namespace {

TEST(CurveThinningTest, KeepsEveryPointOfAShortCurve) {
  const std::vector<double> y = {3, 1, 2};
  EXPECT_EQ(ThinCurve(y, 400), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(CurveThinningTest, BoundsALongCurveAndKeepsItsEndsMinimumAndPeaks) {
  // 10^5 samples of a parabola with its minimum at sample 61803, and one spike at 2000.
  std::vector<double> y(100000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::pow((static_cast<double>(i) - 61803.0) / 1000.0, 2);
  y[2000] += 1e6;
  const std::vector<std::size_t> kept = ThinCurve(y, 400);
  EXPECT_LE(kept.size(), 400u);
  EXPECT_GE(kept.size(), 200u);  // at least one sample per run
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end());  // no index twice
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), y.size() - 1);
  const auto has = [&](std::size_t i) { return std::find(kept.begin(), kept.end(), i) != kept.end(); };
  EXPECT_TRUE(has(61803));  // the optimum
  EXPECT_TRUE(has(2000));   // the spike
}

TEST(CurveThinningTest, TakesABudgetBelowFourAsFour) {
  const std::vector<double> y = {5, 4, 3, 2, 1, 2, 3};
  const std::vector<std::size_t> kept = ThinCurve(y, 1);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 1, 4, 6}));  // ends, and run 1..5's max (1) and min (4)
}

}  // namespace
}  // namespace hopsweep::serve
