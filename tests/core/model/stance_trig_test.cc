#include "core/model/stance_trig.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hopsweep::model {
namespace {

// The series and their reduction against the C library, over the whole stance range and both
// sides of the reduction's switch at pi/4. The library is within 1 ulp; the series within ~2,
// so 4 ulp of the larger of the two results (and 4 ulp of 1 near cos = 1) bounds the gap.
TEST(StanceSinCos, AgreesWithTheLibraryToAFewUlp) {
  const double ulp = std::ldexp(1.0, -52);
  const int n = 200001;
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double theta = -1.5707963 + 3.1415926 * i / (n - 1);
    const SinCos got = StanceSinCos(theta);
    const double s = std::sin(theta), c = std::cos(theta);
    const double sin_err = std::abs(got.sin - s) / std::max(std::abs(s), 0x1p-1022);
    const double cos_err = std::abs(got.cos - c) / std::max(std::abs(c), 0x1p-1022);
    worst = std::max({worst, sin_err, cos_err});
    ASSERT_LE(sin_err, 4 * ulp) << theta;
    ASSERT_LE(cos_err, 4 * ulp) << theta;
    ASSERT_EQ(StanceCos(theta), got.cos) << theta;
  }
  EXPECT_GT(worst, 0.0);  // the series are not the library's functions
}

TEST(StanceSinCos, KeepsSymmetryAndTheReductionSeam) {
  for (double theta : {1e-300, 1e-8, 0.3, 0.78539816339744828, 0.78539816339744839, 1.2, 1.5707963}) {
    const SinCos plus = StanceSinCos(theta), minus = StanceSinCos(-theta);
    EXPECT_EQ(minus.sin, -plus.sin) << theta;
    EXPECT_EQ(minus.cos, plus.cos) << theta;
  }
  EXPECT_EQ(StanceSinCos(0.0).sin, 0.0);
  EXPECT_EQ(StanceSinCos(0.0).cos, 1.0);
}

// Beyond the stance's range (a fall guard's far side) the library's functions are used.
TEST(StanceSinCos, OutsideTheStanceRangeIsTheLibrary) {
  for (double theta : {1.5707963267948966, 2.0, -3.0, 10.0, 1e6}) {
    EXPECT_EQ(StanceSinCos(theta).sin, std::sin(theta)) << theta;
    EXPECT_EQ(StanceSinCos(theta).cos, std::cos(theta)) << theta;
  }
}

}  // namespace
}  // namespace hopsweep::model
