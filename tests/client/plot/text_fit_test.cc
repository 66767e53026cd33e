#include "client/plot/text_fit.h"

#include <gtest/gtest.h>

namespace hopsweep::plot {
namespace {

TEST(TextFitTest, CountsGlyphsNotBytesOrEscapes) {
  EXPECT_EQ(VisibleChars("abc"), 3u);
  EXPECT_EQ(VisibleChars("θ0 (deg)"), 8u);           // θ is two bytes, one glyph
  EXPECT_EQ(VisibleChars("#gh#d0,opt#u (deg)"), 12u); // θ, 0,opt, then " (deg)"
  EXPECT_EQ(VisibleChars("a##b"), 3u);
}

TEST(TextFitTest, KeepsALineThatFitsAndShrinksOneThatDoesNot) {
  // 50 glyphs at 5 mm: estimated 50 * 0.72 * 5 = 180 mm.
  const std::string line(50, 'x');
  EXPECT_DOUBLE_EQ(FittedScale(line, 0.8, 5.0, 200.0), 0.8);
  EXPECT_DOUBLE_EQ(FittedScale(line, 0.8, 5.0, 120.0), 0.8 * 120.0 / 180.0);  // in proportion
  // Never below the floor: 0.55 of the scale.
  EXPECT_DOUBLE_EQ(FittedScale(line, 0.8, 5.0, 10.0), 0.8 * 0.55);
}

}  // namespace
}  // namespace hopsweep::plot
