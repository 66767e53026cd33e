#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "client/plot/cell_heatmaps.h"
#include "client/plot/curves.h"
#include "client/plot/plot_error.h"

// The figures `hopsweep plot` and the report draw, as built from cells (before PLplot renders
// them): their words come from the parameter table, their points from the optima.

namespace hopsweep::plot {
namespace {

analysis::CellOptimum Cell(std::int64_t id, double m, double k, double h, double theta_opt) {
  analysis::CellOptimum o;
  o.cell_id = id;
  o.params.robot.mass_kg = m;
  o.params.robot.stiffness_N_per_m = k;
  o.apex_height_m = h;
  o.theta0_opt_deg = theta_opt;
  o.ehat_min = 4.0 + m / 10;
  return o;
}

// Cells with a parabola of samples each, e_hat = ehat_min + (theta - theta_opt)^2 / 100.
SweepData Data(const std::vector<analysis::CellOptimum>& cells) {
  SweepData data;
  data.optima = cells;
  for (const auto& o : cells) {
    for (double theta = 10; theta <= 30; theta += 1) {
      data.samples[o.cell_id].push_back(
          {theta, o.ehat_min + (theta - o.theta0_opt_deg) * (theta - o.theta0_opt_deg) / 100, 10, true, true});
    }
  }
  return data;
}

TEST(FigureBuilders, CurvesNameTheVaryingColumnAndMarkEachOptimum) {
  const SweepData data = Data({Cell(1, 10, 10000, 0.57, 17.3), Cell(2, 20, 10000, 0.57, 19.0)});
  const LinePlot plot = CurvePlot({"s1", FigureKind::kCurves, "", "", "", {}}, data);
  EXPECT_EQ(plot.x_label, "touchdown angle #gh#d0#u (deg)");
  EXPECT_EQ(plot.y_label, "energy per metre ê (J/m)");
  EXPECT_EQ(plot.subtitle, "sweep s1: model full, k = 10000 N/m, L = 0.5 m, h = 0.57 m");
  ASSERT_EQ(plot.series.size(), 2u);
  EXPECT_EQ(plot.series[0].label, "m = 10 kg: 17.30°");
  EXPECT_EQ(plot.series[1].label, "m = 20 kg: 19.00°");
  ASSERT_EQ(plot.points.size(), 2u);
  EXPECT_EQ(plot.points[1].x, 19.0);
  EXPECT_EQ(plot.points[1].y, 6.0);
  EXPECT_EQ(plot.series[0].x.size(), 21u);
}

TEST(FigureBuilders, HeatmapPutsEachOptimumAtItsCellOnLabelledAxes) {
  const SweepData data = Data({Cell(1, 10, 8000, 0.57, 17.0), Cell(2, 20, 8000, 0.57, 19.0),
                               Cell(3, 10, 12000, 0.57, 16.0), Cell(4, 20, 12000, 0.57, 18.0)});
  const Heatmap map = CellHeatmap({"s1", FigureKind::kOptimum, "", "", "", {}}, data);
  EXPECT_EQ(map.x_label, "m (kg)");
  EXPECT_EQ(map.y_label, "k (kN/m)");  // k is shown in kN/m
  EXPECT_EQ(map.field.x, (std::vector<double>{10, 20}));
  EXPECT_EQ(map.field.y, (std::vector<double>{8, 12}));
  EXPECT_EQ(map.field.at(1, 0), 19.0);  // m = 20, k = 8000
  EXPECT_EQ(map.field.at(0, 1), 16.0);  // m = 10, k = 12000
  EXPECT_EQ(map.z_label, "#gh#d0,opt#u (deg)");
}

TEST(FigureBuilders, HeatmapRefusesAnUnfixedColumnUnlessItIsAPanels) {
  std::vector<analysis::CellOptimum> cells = {Cell(1, 10, 8000, 0.57, 17.0), Cell(2, 20, 8000, 0.57, 19.0),
                                              Cell(3, 10, 12000, 0.7, 16.0), Cell(4, 20, 12000, 0.7, 18.0)};
  try {
    CellHeatmap({"s1", FigureKind::kErrors, "", "", "", {}}, Data(cells));
    FAIL() << "h takes two values";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("column h takes 2 values (0.57, 0.7)"), std::string::npos) << e.what();
  }
  // One panel of the report: the cells of one motor, which its subtitle names.
  for (auto& o : cells) o.params.motor.transmission_rad_per_m = 20;
  cells.resize(2);
  const Heatmap panel = CellHeatmap({"s1", FigureKind::kErrors, "m", "k", "", {"ge"}}, Data(cells));
  EXPECT_EQ(panel.subtitle, "model full, L = 0.5 m, h = 0.57 m, g#de#u = 20 rad/m · grey: no cell (or h <= L)");
}

// lambda falling linearly through +1 at 20.5 deg: self-stable above it.
double Eigenvalue(double theta) { return 1.0 + (20.5 - theta) / 10.0; }

TEST(FigureBuilders, CurvesAreDashedWhereNotSelfStableAndMarkTheBoundary) {
  SweepData data = Data({Cell(1, 10, 10000, 0.57, 17.3)});
  for (SamplePoint& p : data.samples[1]) p.eigenvalue = Eigenvalue(p.theta_deg);
  const LinePlot plot = CurvePlot({"s1", FigureKind::kCurves, "", "", "", {}}, data);
  ASSERT_EQ(plot.series.size(), 1u);
  const Series& s = plot.series[0];
  // 21 grid points and the boundary between 20 and 21 deg.
  ASSERT_EQ(s.x.size(), 22u);
  ASSERT_EQ(s.segment_dashed.size(), 21u);
  ASSERT_EQ(plot.boundaries.size(), 1u);
  // Linear |lambda| - 1 interpolated linearly: exact up to round-off of a few operations on ~20.
  EXPECT_NEAR(plot.boundaries[0].x, 20.5, 1e-12);
  EXPECT_EQ(s.x[11], plot.boundaries[0].x);
  for (std::size_t i = 0; i < s.segment_dashed.size(); ++i) {
    EXPECT_EQ(s.segment_dashed[i], i < 11) << "segment from " << s.x[i];  // 10..20 deg, then the boundary
  }
  EXPECT_FALSE(plot.dashed_label.empty());
  EXPECT_FALSE(plot.boundaries_label.empty());
}

TEST(FigureBuilders, CurvesWithoutEigenvaluesStayAsTheyWere) {
  const LinePlot plot = CurvePlot({"s1", FigureKind::kCurves, "", "", "", {}}, Data({Cell(1, 10, 10000, 0.57, 17.3)}));
  EXPECT_TRUE(plot.series[0].segment_dashed.empty());
  EXPECT_TRUE(plot.boundaries.empty());
  EXPECT_TRUE(plot.dashed_label.empty());
}

TEST(FigureBuilders, PremiumHeatmapPutsEachCellsPremiumAndGreysCellsWithoutAStableGait) {
  std::vector<analysis::CellOptimum> cells = {Cell(1, 10, 8000, 0.57, 17.0), Cell(2, 20, 8000, 0.57, 19.0),
                                              Cell(3, 10, 12000, 0.57, 16.0), Cell(4, 20, 12000, 0.57, 18.0)};
  cells[0].stable_premium_pct = 1.5;
  cells[1].stable_premium_pct = 0.0;
  cells[2].stable_premium_pct = 4.25;
  const Heatmap map = CellHeatmap({"s1", FigureKind::kPremium, "", "", "", {}}, Data(cells));
  EXPECT_EQ(map.field.at(0, 0), 1.5);   // m = 10, k = 8000
  EXPECT_EQ(map.field.at(1, 0), 0.0);   // m = 20, k = 8000
  EXPECT_EQ(map.field.at(0, 1), 4.25);  // m = 10, k = 12000
  EXPECT_TRUE(std::isnan(map.field.at(1, 1)));
  EXPECT_EQ(map.z_label, "premium (%)");
  for (auto& o : cells) o.stable_premium_pct.reset();
  try {
    CellHeatmap({"s1", FigureKind::kPremium, "", "", "", {}}, Data(cells));
    FAIL() << "no cell has a premium";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("plot premium: no selected cell has a self-stable gait"), std::string::npos) << e.what();
  }
}

TEST(FigureBuilders, PremiumIsAFigureKind) {
  EXPECT_EQ(ParseFigureKind("premium"), FigureKind::kPremium);
  EXPECT_EQ(Name(FigureKind::kPremium), "premium");
  EXPECT_NE(FigureKindNames().find("premium"), std::string::npos);
}

}  // namespace
}  // namespace hopsweep::plot
