#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <regex>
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

struct Point {
  double x, y;
};

struct Bounds {
  double x0, x1, y0, y1;
  bool Contains(const Point& p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  Bounds With(const Bounds& b) const {
    return {std::min(x0, b.x0), std::max(x1, b.x1), std::min(y0, b.y0), std::max(y1, b.y1)};
  }
};

Bounds BoundsOf(const std::vector<Point>& points) {
  Bounds b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Point& p : points) b = b.With({p.x, p.x, p.y, p.y});
  return b;
}

// The vertices of every <path> of the (cairo) SVG whose style contains each of `styles`.
std::vector<std::vector<Point>> Paths(const std::string& svg, const std::vector<std::string>& styles) {
  static const std::regex path(R"re(<path style="([^"]*)" d="([^"]*)")re");
  static const std::regex pair(R"re([ML] ([-0-9.]+) ([-0-9.]+))re");
  std::vector<std::vector<Point>> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string style = (*it)[1].str();
    if (std::any_of(styles.begin(), styles.end(), [&](const std::string& s) { return style.find(s) == std::string::npos; })) {
      continue;
    }
    const std::string d = (*it)[2].str();
    std::vector<Point> points;
    for (auto p = std::sregex_iterator(d.begin(), d.end(), pair); p != std::sregex_iterator(); ++p) {
      points.push_back({std::stod((*p)[1].str()), std::stod((*p)[2].str())});
    }
    out.push_back(points);
  }
  return out;
}

// Every path stroked in a series' colour (plot_stream.cc's palette, entries 2 to 11, as cairo
// writes them): the curves and the legend's line samples.
std::vector<std::vector<Point>> SeriesPaths(const std::string& svg) {
  static const char* kColours[] = {
      "12.156863%,46.666667%,70.588235%", "100%,49.803922%,5.490196%",        "17.254902%,62.745098%,17.254902%",
      "83.921569%,15.294118%,15.686275%", "58.039216%,40.392157%,74.117647%", "54.901961%,33.72549%,29.411765%",
      "89.019608%,46.666667%,76.078431%", "49.803922%,49.803922%,49.803922%", "73.72549%,74.117647%,13.333333%",
      "9.019608%,74.509804%,81.176471%"};
  std::vector<std::vector<Point>> out;
  for (const char* colour : kColours) {
    // Line caps vary with what PLplot drew before; the width and the colour do not.
    for (auto& p : Paths(svg, {"stroke-width:2;", std::string("stroke:rgb(") + colour + ")"})) {
      out.push_back(std::move(p));
    }
  }
  return out;
}

// The series paths outside the legend's box `box` (those wholly inside it are its samples).
std::vector<std::vector<Point>> Curves(const std::string& svg, const Bounds& box, std::size_t* samples) {
  std::vector<std::vector<Point>> curves;
  *samples = 0;
  for (auto& p : SeriesPaths(svg)) {
    if (std::all_of(p.begin(), p.end(), [&](const Point& v) { return box.Contains(v); })) ++*samples;
    else curves.push_back(std::move(p));
  }
  return curves;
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

// The big-endian 32-bit number at `at` (a PNG's IHDR width at 16, height at 20).
std::uint32_t BigEndian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST(PlotTest, LinePlotWritesAPngOfTheAskedSize) {
  ScratchDir dir;
  const std::string path = dir.path() + "/curves.png";
  Render(Parabolas(), path, 800, 500);
  const std::string bytes = ReadFile(path);
  ASSERT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian(bytes, 16), 800u);
  EXPECT_EQ(BigEndian(bytes, 20), 500u);  // the legend found room inside the plot area
  EXPECT_GT(std::filesystem::file_size(path), kNonTrivialBytes);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(path + ".legend"));
}

TEST(PlotTest, HeatmapSvgDrawsTheContoursInRedOnTheAskedPage) {
  ScratchDir dir;
  const std::string path = dir.path() + "/map.svg";
  Render(KnownField(), path);
  const std::string text = ReadFile(path);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u) << text.substr(0, 80);
  EXPECT_NE(text.find("viewBox=\"0 0 1000 680\""), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  // The contours of the 2 x 2 field (7 levels over 1..4): red strokes (palette entry 5).
  EXPECT_GE(Paths(text, {"stroke:rgb(83.921569%,15.294118%,15.686275%)"}).size(), 1u);
  Heatmap plain = KnownField();
  plain.contours.reset();
  Render(plain, dir.path() + "/plain.svg");
  EXPECT_TRUE(Paths(ReadFile(dir.path() + "/plain.svg"), {"stroke:rgb(83.921569%,15.294118%,15.686275%)"}).empty());
}

TEST(PlotTest, LegendSitsWhereNoCurvePasses) {
  ScratchDir dir;
  const std::string path = dir.path() + "/curves.svg";
  Render(Parabolas(), path);
  const std::string svg = ReadFile(path);
  const std::vector<std::vector<Point>> legend = Paths(svg, {"fill:rgb(100%,100%,100%)"});
  ASSERT_EQ(legend.size(), 1u);  // the legend's background
  const Bounds box = BoundsOf(legend[0]);
  std::size_t samples = 0;
  const std::vector<std::vector<Point>> curves = Curves(svg, box, &samples);
  EXPECT_EQ(samples, 2u);  // the two series' entries
  ASSERT_EQ(curves.size(), 2u);
  for (const auto& curve : curves) {
    for (const Point& p : curve) EXPECT_FALSE(box.Contains(p)) << p.x << ", " << p.y;
  }
  // Inside the plot area: the parabolas leave the top centre free; the page keeps its size.
  EXPECT_NE(svg.find("viewBox=\"0 0 1000 680\""), std::string::npos);
}

TEST(PlotTest, LegendLeavesTheShadedIntervalsUncovered) {
  LinePlot plot;
  plot.title = "a rising line, its left half shaded";
  Series s;
  s.label = "rising";
  s.x = {0, 30};
  s.y = {0, 1};
  plot.series.push_back(s);
  plot.shaded = {{0, 15}};  // the top left, free of the line, is shaded: not the legend's spot
  ScratchDir dir;
  const std::string path = dir.path() + "/shaded.svg";
  Render(plot, path);
  const std::string svg = ReadFile(path);
  const std::vector<std::vector<Point>> legend = Paths(svg, {"fill:rgb(100%,100%,100%)"});
  const std::vector<std::vector<Point>> shade = Paths(svg, {"fill:rgb(100%,83.921569%,83.921569%)"});
  ASSERT_EQ(legend.size(), 1u);
  ASSERT_EQ(shade.size(), 1u);
  const Bounds box = BoundsOf(legend[0]), shaded = BoundsOf(shade[0]);
  EXPECT_TRUE(box.x0 > shaded.x1 || box.x1 < shaded.x0) << "legend " << box.x0 << ".." << box.x1 << ", shaded "
                                                       << shaded.x0 << ".." << shaded.x1;
  EXPECT_NE(svg.find("viewBox=\"0 0 1000 680\""), std::string::npos);  // inside: the bottom right is free
}

TEST(PlotTest, CrowdedLegendGoesBelowThePlotOnATallerPage) {
  LinePlot plot;
  plot.title = "lines everywhere";
  for (int i = 0; i < 12; ++i) {  // horizontal lines across the whole plot area
    Series s;
    s.label = "a long legend entry naming line number " + std::to_string(i);
    s.x = {0, 30};
    s.y = {static_cast<double>(i), static_cast<double>(i)};
    plot.series.push_back(s);
  }
  ScratchDir dir;
  const std::string path = dir.path() + "/crowded.svg";
  Render(plot, path);
  const std::string svg = ReadFile(path);
  EXPECT_EQ(svg.find("viewBox=\"0 0 1000 680\""), std::string::npos);  // taller than asked
  const std::vector<std::vector<Point>> legend = Paths(svg, {"fill:rgb(100%,100%,100%)"});
  ASSERT_EQ(legend.size(), 1u);
  const Bounds box = BoundsOf(legend[0]);
  std::size_t samples = 0;
  const std::vector<std::vector<Point>> curves = Curves(svg, box, &samples);
  EXPECT_EQ(samples, 12u);
  ASSERT_EQ(curves.size(), 12u);
  Bounds drawn{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const auto& curve : curves) drawn = drawn.With(BoundsOf(curve));
  EXPECT_TRUE(box.y1 < drawn.y0 || box.y0 > drawn.y1) << "legend " << box.y0 << ".." << box.y1 << ", curves "
                                                       << drawn.y0 << ".." << drawn.y1;
}

TEST(PlotTest, SegmentStylesDrawDashedRunsAndAreChecked) {
  ScratchDir dir;
  LinePlot plot;
  plot.title = "one parabola";
  Series s;
  s.label = "stable above 15";
  for (double x = 0; x <= 30; x += 1) {
    s.x.push_back(x);
    s.y.push_back(5 + 0.01 * (x - 10) * (x - 10));
  }
  plot.series.push_back(s);
  Render(plot, dir.path() + "/solid.svg");
  for (std::size_t i = 0; i + 1 < s.x.size(); ++i) plot.series[0].segment_dashed.push_back(s.x[i] < 15);
  plot.boundaries = {{0, 15.0, 5.25}};
  plot.boundaries_label = "boundary";
  plot.dashed_label = "dashed: not self-stable";
  Render(plot, dir.path() + "/split.svg");
  // The solid curve is one path (and its legend sample); the split one adds its dashed run's
  // dashes (PLplot draws dashes as pieces) or at least a second run.
  const std::size_t solid = SeriesPaths(ReadFile(dir.path() + "/solid.svg")).size();
  const std::size_t split = SeriesPaths(ReadFile(dir.path() + "/split.svg")).size();
  EXPECT_GT(split, solid);
  plot.series[0].segment_dashed.pop_back();
  EXPECT_THROW(Render(plot, dir.path() + "/bad.svg"), PlotError);
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/bad.svg"));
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

// Drawn in memory: the bytes are a whole PNG or SVG, the same a file render writes, and the
// working folder (where a temporary file would go) gains nothing.
TEST(PlotTest, RenderBytesDrawsInMemoryWhatAFileRenderWrites) {
  ScratchDir dir;
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const std::string png = RenderBytes(Parabolas(), Device::kPng);
  const std::string svg = RenderBytes(KnownField(), Device::kSvg);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  std::filesystem::current_path(before);
  ASSERT_GT(png.size(), kNonTrivialBytes);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(svg.find("</svg>"), std::string::npos);  // the SVG is complete: PLplot closed it
  Render(KnownField(), dir.path() + "/field.svg");
  // cairo numbers its surfaces and images per process: the second drawing's ids are higher.
  const std::regex ids("(surface|image)[0-9]+");
  EXPECT_EQ(std::regex_replace(ReadFile(dir.path() + "/field.svg"), ids, "$1"), std::regex_replace(svg, ids, "$1"));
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
