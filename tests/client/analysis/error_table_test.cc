#include "client/analysis/error_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/model/analytic.h"
#include "core/model/units.h"
#include "tests/test_tolerances.h"

// analysis::ComputeErrors on optima placed at known multiples of the prefactor-free angle, so
// every s is known in closed form: theta_num = c * theta_an gives s = 100 (1 - f / c) for a
// formula of prefactor f.

namespace hopsweep::analysis {
namespace {

using testing::kRoundOff;

// s is a difference of two angles of ~20 deg divided by one of them: it carries their
// round-off, a few ulps of 100, so 1e-11 (percent points) is round-off with margin.
constexpr double kSRoundOff = 1e-11;
// The spread is sqrt(E[s^2] - mean^2): where it is 0 it comes out as the square root of that
// difference's cancellation residue, ~sqrt(100 %^2 * 1e-16) = 1e-7 %.
constexpr double kSpreadRoundOff = 1e-6;

// A cell of mass m and apex height h whose numeric optimum is `factor` times the prefactor-free
// angle (m g h_d / (k L^2))^(1/4).
CellOptimum Planted(double m, double h, double factor) {
  CellOptimum o;
  o.params.robot.mass_kg = m;
  o.apex_height_m = h;
  const double an = *model::PrefactorFreeOptimum(o.params.robot, h);
  o.theta0_opt_deg = factor * an / model::kDegToRad;
  return o;
}

double S(double factor, double prefactor) { return 100.0 * (1.0 - prefactor / factor); }

TEST(ErrorTable, EveryFormulasSIsItsClosedForm) {
  const std::vector<CellOptimum> optima = {Planted(10, 0.7, 1.2), Planted(20, 0.7, 1.2)};
  const ErrorTable table = ComputeErrors(optima, "");
  ASSERT_EQ(table.formulas.size(), 5u);
  EXPECT_EQ(table.formulas[0].name, "prefactor_free");
  EXPECT_EQ(table.formulas[2].name, "eq41");
  ASSERT_EQ(table.formulas[4].name, "fitted");
  // Both cells sit at exactly 1.2 theta_an: the least-squares factor is 1.2 to round-off.
  EXPECT_NEAR(table.formulas[4].factor, 1.2, kRoundOff);
  for (std::size_t c = 0; c < optima.size(); ++c) {
    const std::vector<FormulaError>& e = table.cells[c].formulas;
    ASSERT_EQ(e.size(), 5u);
    EXPECT_NEAR(e[0].s_percent, S(1.2, 1.0), kSRoundOff);  // 16.67 %
    EXPECT_NEAR(e[1].s_percent, S(1.2, model::kPrefactorEq40), kSRoundOff);
    EXPECT_NEAR(e[2].s_percent, 0.0, kSRoundOff);  // Eq. (41) is the planted formula
    EXPECT_NEAR(e[3].s_percent, S(1.2, model::ConsistentPrefactor()), kSRoundOff);
    EXPECT_NEAR(e[2].theta_deg, optima[c].theta0_opt_deg, kRoundOff * optima[c].theta0_opt_deg);
  }
}

TEST(ErrorTable, SummaryStatisticsPerGroup) {
  // At h = 0.6 two cells with s_prefactor_free = 0 % and 20 %; at h = 0.7 one with 10 %.
  const std::vector<CellOptimum> optima = {Planted(10, 0.6, 1.0), Planted(20, 0.6, 1.25), Planted(10, 0.7, 1.0 / 0.9)};
  const ErrorTable by_h = ComputeErrors(optima, "h");
  ASSERT_EQ(by_h.groups.size(), 2u);
  EXPECT_EQ(by_h.groups[0].name, "h=0.6");
  EXPECT_EQ(by_h.groups[0].cells, 2u);
  EXPECT_NEAR(by_h.groups[0].formulas[0].mean, 10.0, kSRoundOff);
  EXPECT_NEAR(by_h.groups[0].formulas[0].spread, 10.0, kSpreadRoundOff);
  EXPECT_NEAR(by_h.groups[0].formulas[0].max_abs, 20.0, kSRoundOff);
  EXPECT_EQ(by_h.groups[1].name, "h=0.7");
  EXPECT_NEAR(by_h.groups[1].formulas[0].mean, 10.0, kSRoundOff);
  EXPECT_NEAR(by_h.groups[1].formulas[0].spread, 0.0, kSpreadRoundOff);
  const ErrorTable all = ComputeErrors(optima, "");
  ASSERT_EQ(all.groups.size(), 1u);
  EXPECT_EQ(all.groups[0].name, "all");
  EXPECT_EQ(all.groups[0].cells, 3u);
  EXPECT_NEAR(all.groups[0].formulas[0].mean, 10.0, kSRoundOff);
  // A name that is no cell column summarises all cells at once.
  EXPECT_EQ(ComputeErrors(optima, "theta0_deg").groups[0].name, "all");
}

TEST(ErrorTable, CellsTheFormulasDoNotApplyToHaveNoErrorsAndNoGroup) {
  CellOptimum motor = Planted(10, 0.7, 1.2);
  motor.constraint_active = true;  // held at theta0,crit: not e_hat's own minimum
  CellOptimum below;  // h < L: no formula
  below.apex_height_m = 0.45;
  below.theta0_opt_deg = 20.0;
  const ErrorTable table = ComputeErrors({motor, below, Planted(20, 0.7, 1.2)}, "");
  EXPECT_TRUE(table.cells[0].formulas.empty());
  EXPECT_TRUE(table.cells[1].formulas.empty());
  EXPECT_EQ(table.cells[2].formulas.size(), 4u);  // one cell: no fitted factor
  ASSERT_EQ(table.groups.size(), 1u);
  EXPECT_EQ(table.groups[0].cells, 1u);
}

}  // namespace
}  // namespace hopsweep::analysis
