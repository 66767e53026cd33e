#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "client/plot/figures.h"
#include "client/plot/plot_data.h"
#include "client/plot/plot_stream.h"
#include "tests/scratch_dir.h"

namespace hopsweep::plot {
namespace {

using hopsweep::testing::ScratchDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A 1000 x 680 plot with axes, text and curves compresses to tens of kB; a blank or broken page
// is a few hundred bytes. 5 kB separates the two with a wide margin.
constexpr std::uintmax_t kNonTrivialBytes = 5000;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

LinePlot Parabolas() {
  LinePlot plot;
  plot.title = "two parabolas";
  plot.x_label = "#gh#d0#u (deg)";
  plot.y_label = "ê (J/m)";
  for (double c : {10.0, 20.0}) {
    Series s;
    s.label = "centre " + std::to_string(c);
    for (double x = 0; x <= 30; x += 0.5) {
      s.x.push_back(x);
      s.y.push_back(5 + 0.01 * (x - c) * (x - c));
    }
    plot.series.push_back(s);
    plot.points.push_back({plot.series.size() - 1, c, 5.0});
  }
  plot.points_label = "optimum";
  plot.shaded = {{25.0, 30.0}};
  plot.shaded_label = "infeasible";
  plot.markers = {{25.0, "critical angle"}};
  return plot;
}

Heatmap KnownField() {
  Heatmap map;
  map.title = "known field";
  map.x_label = "m (kg)";
  map.y_label = "k (N/m)";
  map.z_label = "z";
  map.field = AssembleGrid(std::vector<GridPoint>{{5, 4000, 3}, {5, 20000, 1}, {20, 10000, 7}, {30, 20000, 9}});
  ContourSet contours;
  contours.field = AssembleGrid(std::vector<GridPoint>{{5, 4000, 1}, {5, 20000, 2}, {30, 4000, 3}, {30, 20000, 4}});
  map.contours = contours;
  return map;
}

TEST(PlotTest, LinePlotWritesAPngWithItsSignature) {
  ScratchDir dir;
  const std::string path = dir.path() + "/curves.png";
  Render(Parabolas(), path);
  const std::string bytes = ReadFile(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(std::filesystem::file_size(path), kNonTrivialBytes);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(PlotTest, HeatmapWritesAnSvgDocument) {
  ScratchDir dir;
  const std::string path = dir.path() + "/map.svg";
  Render(KnownField(), path);
  const std::string text = ReadFile(path);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_GT(text.size(), kNonTrivialBytes);
}

TEST(PlotTest, SeveralStreamsInOneProcessEachWriteTheirFile) {
  ScratchDir dir;
  for (int i = 0; i < 3; ++i) {
    Render(Parabolas(), dir.path() + "/a" + std::to_string(i) + ".png");
    Render(KnownField(), dir.path() + "/b" + std::to_string(i) + ".svg");
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(std::filesystem::file_size(dir.path() + "/a" + std::to_string(i) + ".png"), kNonTrivialBytes);
    EXPECT_GT(std::filesystem::file_size(dir.path() + "/b" + std::to_string(i) + ".svg"), kNonTrivialBytes);
  }
}

TEST(PlotTest, UnknownExtensionOrEmptyDataIsAnErrorAndWritesNothing) {
  ScratchDir dir;
  EXPECT_THROW(Render(Parabolas(), dir.path() + "/curves.jpg"), PlotError);
  EXPECT_THROW(Render(LinePlot{}, dir.path() + "/empty.png"), PlotError);
  EXPECT_THROW(Render(Heatmap{}, dir.path() + "/empty.svg"), PlotError);
  EXPECT_THROW(Render(Parabolas(), dir.path() + "/no/such/dir/x.png"), PlotError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(PlotTest, DeviceFollowsTheExtension) {
  EXPECT_EQ(DeviceForPath("a/b.PNG"), Device::kPng);
  EXPECT_EQ(DeviceForPath("x.svg"), Device::kSvg);
  EXPECT_EQ(DeviceForPath("x.pdf"), std::nullopt);
  EXPECT_EQ(DeviceForPath("png"), std::nullopt);
}

TEST(PlotDataTest, AssembleGridPlacesEachCellAndLeavesGapsNaN) {
  const Grid g = KnownField().field;
  EXPECT_EQ(g.x, (std::vector<double>{5, 20, 30}));
  EXPECT_EQ(g.y, (std::vector<double>{4000, 10000, 20000}));
  EXPECT_EQ(g.at(0, 0), 3);
  EXPECT_EQ(g.at(0, 2), 1);
  EXPECT_EQ(g.at(1, 1), 7);
  EXPECT_EQ(g.at(2, 2), 9);
  EXPECT_TRUE(std::isnan(g.at(0, 1)));
  EXPECT_TRUE(std::isnan(g.at(2, 0)));
  EXPECT_EQ(std::count_if(g.z.begin(), g.z.end(), [](double z) { return std::isnan(z); }), 5);
}

TEST(PlotDataTest, TwoValuesAtOnePointAreRejected) {
  const std::vector<GridPoint> twice = {{1, 2, 3}, {1, 2, 4}};
  EXPECT_THROW(AssembleGrid(twice), PlotError);
}

TEST(PlotDataTest, TheDataMinimumGetsTheLowestColour) {
  const Grid g = KnownField().field;
  const auto range = FiniteRange(g.z);
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->first, 1);
  EXPECT_EQ(range->second, 9);
  EXPECT_EQ(ColourPosition(g.at(0, 2), range->first, range->second), 0.0);  // the minimum cell
  EXPECT_EQ(ColourPosition(g.at(2, 2), range->first, range->second), 1.0);
  EXPECT_EQ(ColourPosition(g.at(0, 0), range->first, range->second), 0.25);
}

TEST(PlotDataTest, CellEdgesAreMidpointsAndHalfSpacingsAtTheEnds) {
  EXPECT_EQ(CellEdges(std::vector<double>{5, 20, 30}), (std::vector<double>{-2.5, 12.5, 25, 35}));
  EXPECT_EQ(CellEdges(std::vector<double>{10}), (std::vector<double>{9, 11}));
  EXPECT_TRUE(CellEdges(std::vector<double>{}).empty());
}

TEST(PlotDataTest, InfeasibleRunsBecomeIntervalsToTheMidpoints) {
  const std::vector<double> x = {10, 11, 12, 13, 14, 15};
  const std::vector<bool> tail = {true, true, true, false, false, false};
  const auto t = InfeasibleIntervals(x, tail);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].from, 12.5);
  EXPECT_EQ(t[0].to, 15);
  const std::vector<bool> two = {false, true, false, false, true, true};
  const auto i = InfeasibleIntervals(x, two);
  ASSERT_EQ(i.size(), 2u);
  EXPECT_EQ(i[0].from, 10);
  EXPECT_EQ(i[0].to, 10.5);
  EXPECT_EQ(i[1].from, 11.5);
  EXPECT_EQ(i[1].to, 13.5);
  EXPECT_TRUE(InfeasibleIntervals(x, std::vector<bool>(6, true)).empty());
}

TEST(PlotDataTest, UpwardCrossingInterpolatesLinearly) {
  const std::vector<double> x = {13, 13.5, 14, 14.5}, v = {45, 47, 49, 51};
  EXPECT_DOUBLE_EQ(*UpwardCrossing(x, v, 48), 13.75);
  EXPECT_FALSE(UpwardCrossing(x, v, 60).has_value());
  EXPECT_FALSE(UpwardCrossing(x, v, 40).has_value());  // never below: no crossing
}

}  // namespace
}  // namespace hopsweep::plot
