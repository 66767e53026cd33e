#include "client/serve/plot_panels.h"

#include <gtest/gtest.h>

namespace hopsweep::serve {
namespace {

const std::vector<std::string> kColumns = {"model", "m", "k", "h", "vmax"};
const std::vector<std::string> kText = {"model"};

std::vector<PanelCell> Grid(const std::vector<std::string>& models, const std::vector<std::string>& ms,
                            const std::vector<std::string>& ks, const std::vector<std::string>& hs) {
  std::vector<PanelCell> cells;
  for (const auto& model : models)
    for (const auto& m : ms)
      for (const auto& k : ks)
        for (const auto& h : hs) cells.push_back({{{"model", model}, {"m", m}, {"k", k}, {"h", h}, {"vmax", ""}}, false});
  return cells;
}

std::vector<std::string> Names(const PanelPlan& plan) {
  std::vector<std::string> names;
  for (const auto& p : plan.panels) names.push_back(p.name);
  return names;
}

TEST(PlotPanelsTest, HeatmapsOverTheFirstTwoAxesOnePanelPerValueOfTheRest) {
  const PanelPlan plan = PlanPanels(Grid({"slip"}, {"8", "10"}, {"8000", "10000"}, {"0.6", "0.7", "0.65"}), kColumns, kText, {});
  EXPECT_EQ(Names(plan), (std::vector<std::string>{"curves-1", "curves-2", "curves-3", "optimum-1",
                                                   "optimum-2", "optimum-3", "errors-1", "errors-2", "errors-3"}));
  const PlotPanel& first = plan.panels[3];
  EXPECT_EQ(first.x_axis, "m");
  EXPECT_EQ(first.y_axis, "k");
  ASSERT_EQ(first.fixed.size(), 1u);
  EXPECT_EQ(first.fixed[0], (std::pair<std::string, std::string>{"h", "0.6"}));
  EXPECT_EQ(plan.panels[4].fixed[0].second, "0.65");  // by value, not as first seen
  EXPECT_EQ(first.cells.size(), 4u);
  // Curves as the paper's Fig. 3: one panel per apex height, a line per cell (3 panels of 4,
  // fewer than along m's 6 panels of 2).
  ASSERT_EQ(plan.panels[0].fixed.size(), 1u);
  EXPECT_EQ(plan.panels[0].fixed[0].first, "h");
  EXPECT_EQ(plan.panels[0].cells.size(), 4u);
  EXPECT_TRUE(plan.notes.empty());
}

TEST(PlotPanelsTest, CurvesAlongTheFirstAxisWhenFigThreesPanelsWouldHaveMoreThan16Lines) {
  std::vector<std::string> ms, ks;
  for (int i = 0; i < 6; ++i) ms.push_back(std::to_string(5 + i));
  for (int i = 0; i < 3; ++i) ks.push_back(std::to_string(8000 + 1000 * i));
  const PanelPlan plan = PlanPanels(Grid({"slip"}, ms, ks, {"0.6", "0.7"}), kColumns, kText, {});  // 18 per h
  ASSERT_FALSE(plan.panels.empty());
  EXPECT_EQ(plan.panels[0].fixed.size(), 2u);  // k and h: curves along m
  EXPECT_EQ(plan.panels[0].cells.size(), 6u);
}

TEST(PlotPanelsTest, AHeatmapPanelOfOneCellIsLeftOutWithANote) {
  // h = 0.57 m has one robot, h = 0.7 m four: the paper's main job in small.
  std::vector<PanelCell> cells = Grid({"slip"}, {"8", "10"}, {"8000", "10000"}, {"0.7"});
  cells.push_back({{{"model", "slip"}, {"m", "10"}, {"k", "10000"}, {"h", "0.57"}, {"vmax", ""}}, false});
  const PanelPlan plan = PlanPanels(cells, kColumns, kText, {});
  int heatmaps = 0;
  for (const auto& p : plan.panels) {
    if (p.kind == plot::FigureKind::kOptimum || p.kind == plot::FigureKind::kErrors) {
      ++heatmaps;
      EXPECT_EQ(p.cells.size(), 4u) << p.name;
    }
  }
  EXPECT_EQ(heatmaps, 2);
  ASSERT_EQ(plan.notes.size(), 2u);
  EXPECT_EQ(plan.notes[0], "optimum: 1 of 2 panels drawn (one per value of h); 1 of one cell, a value in the optimum "
                           "table; the query page selects any cells");
}

TEST(PlotPanelsTest, OneNumericAxisGivesCurvesAndSaysWhyNoHeatmap) {
  const PanelPlan plan = PlanPanels(Grid({"slip", "full"}, {"10"}, {"10000"}, {"0.57", "0.7"}), kColumns, kText, {});
  EXPECT_EQ(Names(plan), (std::vector<std::string>{"curves-1", "curves-2"}));  // one per model
  EXPECT_EQ(plan.panels[0].fixed[0].first, "model");
  ASSERT_EQ(plan.notes.size(), 1u);
  EXPECT_EQ(plan.notes[0], "optimum and error heatmaps need two numeric cell columns that vary; this sweep varies h");
}

TEST(PlotPanelsTest, TooManyCurvesForOnePanelAreLeftOutWithANote) {
  std::vector<std::string> ms;
  for (int i = 0; i < 20; ++i) ms.push_back(std::to_string(5 + i));
  const PanelPlan plan = PlanPanels(Grid({"slip"}, ms, {"10000"}, {"0.6"}), kColumns, kText, {});
  EXPECT_TRUE(Names(plan).empty());
  ASSERT_EQ(plan.notes.size(), 2u);
  EXPECT_NE(plan.notes[0].find("1 have more than 16 curves"), std::string::npos) << plan.notes[0];
}

TEST(PlotPanelsTest, MotorPanelsOnlyWhereAVoltageLimitApplies) {
  std::vector<PanelCell> cells = Grid({"slip"}, {"8", "10"}, {"10000"}, {"0.6", "0.7"});
  cells[0].motor_limited = true;
  cells[0].values["vmax"] = "48";
  const PanelPlan plan = PlanPanels(cells, kColumns, kText, {});
  int motor = 0;
  for (const auto& p : plan.panels) motor += p.kind == plot::FigureKind::kMotor;
  EXPECT_EQ(motor, 1);
}

}  // namespace
}  // namespace hopsweep::serve
