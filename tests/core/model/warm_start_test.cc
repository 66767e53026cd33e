#include "core/model/warm_start.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_tolerances.h"

namespace hopsweep::model {
namespace {

double Speed(const WarmStart& w, double key) { return w.Guess(key)->apex_speed_m_per_s; }

TEST(WarmStart, EmptyHasNoGuess) { EXPECT_FALSE(WarmStart().Guess(0.2).has_value()); }

TEST(WarmStart, SinglePointIsTheGuess) {
  WarmStart w;
  w.Remember(0.2, 3.0);
  EXPECT_EQ(Speed(w, 0.3), 3.0);
}

TEST(WarmStart, TwoPointsGiveTheirLine) {
  WarmStart w;
  w.Remember(0.1, 1.0);
  w.Remember(0.2, 2.0);
  EXPECT_NEAR(Speed(w, 0.15), 1.5, testing::kRoundOff);
  EXPECT_NEAR(Speed(w, 0.3), 3.0, testing::kRoundOff);
}

// Any polynomial of degree < kWarmStartPoints is predicted exactly, between the points and
// beyond them; the nearest points are used, wherever they lie.
TEST(WarmStart, PredictsAQuinticExactlyFromItsSixNearestPoints) {
  auto quintic = [](double t) { return 2.0 + t - 3.0 * t * t + 0.5 * std::pow(t, 5); };
  WarmStart w;
  for (double t : {5.0, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) w.Remember(t, quintic(t));
  w.Remember(0.7, 99.0);  // far from 0.25 and 0.6 next to the others: not among the six nearest
  EXPECT_NEAR(Speed(w, 0.25), quintic(0.25), 1e-14);  // interpolation, from 0.0 .. 0.5
  // 0.6: nearest are 0.7 (wrong on purpose), 0.5, 0.4, 0.3, 0.2, 0.1: not the quintic's value.
  EXPECT_GT(std::abs(Speed(w, 0.6) - quintic(0.6)), 1.0);
  WarmStart line;
  for (double t : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}) line.Remember(t, quintic(t));
  // Extrapolation one step beyond: the six weights sum |.| to 63 (round-off times that).
  EXPECT_NEAR(Speed(line, 0.6), quintic(0.6), 1e-13);
}

TEST(WarmStart, NeverGuessesANonPositiveSpeed) {
  WarmStart w;
  w.Remember(0.3, 1.0);
  w.Remember(0.4, 3.0);
  EXPECT_EQ(Speed(w, 0.1), 1.0);  // the line would give -3: the nearest gait's speed instead
}

// The curvature a solve measured travels to the next kCurvatureReach neighbours, no further:
// past that it is measured again (warm_start.h).
TEST(WarmStart, CarriesTheNearestMeasuredCurvatureWithinItsReach) {
  WarmStart w;
  w.Remember(0.0, 1.0, 0.25);
  for (int i = 1; i < kCurvatureReach; ++i) w.Remember(0.01 * i, 1.0);
  EXPECT_EQ(w.Guess(0.01 * kCurvatureReach)->curvature_rad_s2_per_m2, 0.25);
  w.Remember(0.01 * kCurvatureReach, 1.0);
  EXPECT_EQ(w.Guess(0.01 * (kCurvatureReach + 1))->curvature_rad_s2_per_m2, 0.0);
  w.Remember(0.5, 1.0, 0.5);  // a nearer measurement wins
  EXPECT_EQ(w.Guess(0.45)->curvature_rad_s2_per_m2, 0.5);
}

}  // namespace
}  // namespace hopsweep::model
