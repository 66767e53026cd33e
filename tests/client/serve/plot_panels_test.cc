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
  EXPECT_EQ(Names(plan), (std::vector<std::string>{"curves-1", "curves-2", "curves-3", "curves-4", "optimum-1",
                                                   "optimum-2", "optimum-3", "errors-1", "errors-2", "errors-3"}));
  const PlotPanel& first = plan.panels[4];
  EXPECT_EQ(first.x_axis, "m");
  EXPECT_EQ(first.y_axis, "k");
  ASSERT_EQ(first.fixed.size(), 1u);
  EXPECT_EQ(first.fixed[0], (std::pair<std::string, std::string>{"h", "0.6"}));
  EXPECT_EQ(plan.panels[5].fixed[0].second, "0.65");  // by value, not as first seen
  EXPECT_EQ(first.cells.size(), 4u);
  // Curves run along m: one panel per (k, h), 2 curves each; 6 groups, 4 drawn.
  EXPECT_EQ(plan.panels[0].cells.size(), 2u);
  ASSERT_EQ(plan.notes.size(), 1u);
  EXPECT_EQ(plan.notes[0], "curves: 4 of 6 panels drawn (one per value of k, h); the query page selects any cells");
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
