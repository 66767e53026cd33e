#include "client/plot/design_figures.h"

#include <gtest/gtest.h>

#include <cmath>

#include "client/plot/plot_error.h"

namespace hopsweep::plot {
namespace {

TEST(DesignFigures, ParetoDrawsTheFrontBySpeedAndCapsTheMarks) {
  ParetoData d{"design-1", "d", "forward speed (m/s)", {{3.2, 1.1}, {3.0, 1.0}}, {{3.0, 1.0}, {3.2, 1.1}, {2.0, 9.0}}};
  const LinePlot p = ParetoPlot(d);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].x, (std::vector<double>{3.0, 3.2}));  // sorted along the x axis
  // The front spans 1.0..1.1 J/m: marks up to one span above it (1.2), not the 9 J/m design.
  EXPECT_EQ(p.points.size(), 2u);
  EXPECT_THROW(ParetoPlot({"design-1", "d", "speed", {}, {}}), PlotError);
}

TEST(DesignFigures, ConvergenceShowsUpToTwiceTheBest) {
  const double nan = std::nan("");
  ConvergenceData d{"design-1", "d", {nan, 30.0, 1.5, 1.0, 1.0}, {nan, 30.0, 1.5, 1.0, 2.5}, 2};
  const LinePlot p = ConvergencePlot(d);
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.series[0].x, (std::vector<double>{3, 4, 5}));  // 30 J/m is more than twice the best
  EXPECT_EQ(p.points.size(), 2u);                            // 1.5 and 1.0; 2.5 > 2 x 1.0
  ASSERT_EQ(p.markers.size(), 1u);
  EXPECT_EQ(p.markers[0].x, 2.5);                             // between the scan and the search
  EXPECT_THROW(ConvergencePlot({"design-1", "d", {nan}, {nan}, 1}), PlotError);
}

}  // namespace
}  // namespace hopsweep::plot
