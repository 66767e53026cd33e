#include "client/analysis/cell_optima.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/spec/point_key.h"
#include "core/spec/sweep_spec.h"
#include "core/store/results_store.h"
#include "tests/client/sweep_rows.h"
#include "tests/scratch_dir.h"

// analysis::CellOptima on sweeps written here through ResultsStore with planted answers: an
// exact parabola in theta0 whose vertex lies between grid points, a motor that saturates before
// the minimum, a minimum beyond the scanned range, a cell without a gait, and an adaptive sweep
// whose stored point is its search's optimum.

namespace hopsweep::analysis {
namespace {

using testing::ScratchDir;

// Vertex of the planted parabola, deg: between the 0.5 deg grid points 17.0 and 17.5.
constexpr double kVertexDeg = 17.3;
constexpr double kMinimum = 5.0;      // J/m, e_hat at the vertex
constexpr double kCurvature = 0.01;   // J/m per deg^2
// The parabola through three points of an exact parabola has the same vertex up to round-off
// in the differences of e_hat (~5 J/m, differing by ~1e-3 J/m: 1e-16 * 5 / 1e-3 relative, a
// vertex good to ~1e-12 deg); 1e-9 deg bounds that and is 10^8 times finer than the grid.
constexpr double kVertexToleranceDeg = 1e-9;
// Grid angles are decoded in radians and stored in degrees: equal to the spec's up to the
// rounding of that conversion, a few ulps of ~20 deg (4e-15 each).
constexpr double kDegreeRoundTrip = 1e-12;
// The motor of the limited cell saturates above this angle, deg (a grid point).
constexpr double kMotorLimitDeg = 15.0;

double Parabola(double theta_deg) { return kMinimum + kCurvature * (theta_deg - kVertexDeg) * (theta_deg - kVertexDeg); }

// m = 10: the parabola (m = 20: e_hat falling towards the range's end, or no gait at all with
// the limited motor); with V_max the motor saturates above kMotorLimitDeg.
const char* kGridSpec = R"(
name = "planted"
model = "slip"
[robot]
m = [10.0, 20.0]
k = 10000.0
h = 0.57
theta0 = { from = 10.0, to = 25.0, step = 0.5 }
[[motor]]
ge = 50.0
[[motor]]
ge = 20.0
vmax = 48.0
)";

const char* kAdaptiveSpec = R"(
name = "planted-adaptive"
model = "slip"
[robot]
m = [10.0, 20.0]
k = 10000.0
h = 0.57
theta0 = "optimize"
[optimize]
from = 5.0
to = 35.0
tol = 0.01
)";

// A sample at (params, gait) with e_hat `ehat` and the given status and motor feasibility.
store::RecordedSample Sample(std::uint64_t idx, const model::HopperParams& params, const model::GaitParams& gait,
                             model::SampleStatus status, double ehat, bool feasible) {
  store::RecordedSample s;
  s.idx = idx;
  s.params = params;
  s.gait = gait;
  s.status = status;
  s.values.assign(model::SampleFields().size(), 1.0);
  s.values[model::SampleFieldIndex("ehat")] = ehat;
  s.values[model::SampleFieldIndex("feasible_stance")] = feasible ? 1.0 : 0.0;
  return s;
}

void WriteGridSweep(store::ResultsStore& store, const std::string& id) {
  const spec::SweepSpec spec = spec::ParseSpec(kGridSpec, "planted.toml", {});
  store.CreateSweep(testing::DoneSweepRow(id, spec));
  std::vector<store::RecordedSample> batch;
  for (std::uint64_t idx = 0; idx < spec.total_points; ++idx) {
    const spec::Point p = spec::PointAt(spec, idx);
    const double theta = model::RadToDeg(p.gait.touchdown_angle_rad);
    const bool heavy = p.params.robot.mass_kg == 20.0, limited = p.params.motor.max_voltage_V.has_value();
    const bool saturates = limited && theta > kMotorLimitDeg + 1e-9;
    model::SampleStatus status = saturates ? model::SampleStatus::kMotorSaturates : model::SampleStatus::kOk;
    if (heavy && limited) status = model::SampleStatus::kNoPeriodicGait;
    batch.push_back(Sample(idx, p.params, p.gait, status, heavy ? 30.0 - theta : Parabola(theta), !saturates));
  }
  store.Record(id, {"worker", "host", "test"}, batch);
}

const CellOptimum& Find(const std::vector<CellOptimum>& optima, double m, bool limited) {
  for (const CellOptimum& o : optima) {
    if (o.params.robot.mass_kg == m && o.params.motor.max_voltage_V.has_value() == limited) return o;
  }
  throw std::runtime_error("no such cell");
}

class CellOptimaTest : public ::testing::Test {
 protected:
  ScratchDir dir_;
  std::string db_ = dir_.path() + "/planted.db";
};

TEST_F(CellOptimaTest, ParabolaRefinementRecoversThePlantedVertex) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteGridSweep(store, "g");
  const std::vector<CellOptimum> optima = CellOptima(store, "g");
  const CellOptimum& o = Find(optima, 10.0, false);
  EXPECT_EQ(o.theta0_grid_deg, 17.5);  // the grid point nearest the vertex
  EXPECT_NEAR(o.theta0_opt_deg, kVertexDeg, kVertexToleranceDeg);
  EXPECT_NEAR(o.ehat_min, kMinimum, kCurvature * kVertexToleranceDeg);
  EXPECT_NEAR(o.error_bound_deg, 17.5 - kVertexDeg, kVertexToleranceDeg);
  EXPECT_FALSE(o.on_edge);
  EXPECT_FALSE(o.constraint_active);
  EXPECT_EQ(o.points, 31);  // 10 .. 25 deg in 0.5 deg steps
  EXPECT_EQ(ActiveConstraint(o), "none");
  EXPECT_EQ(o.apex_height_m, 0.57);
  EXPECT_EQ(o.params.motor.transmission_rad_per_m, 50.0);
}

TEST_F(CellOptimaTest, MotorLimitedCellStopsAtTheLastFeasibleAngle) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteGridSweep(store, "g");
  const CellOptimum& o = Find(CellOptima(store, "g"), 10.0, true);
  EXPECT_TRUE(o.motor_limited);
  EXPECT_NEAR(o.theta0_opt_deg, kMotorLimitDeg, kDegreeRoundTrip);  // e_hat still falls there: the motor binds
  EXPECT_EQ(o.ehat_min, Parabola(o.theta0_grid_deg));
  EXPECT_TRUE(o.constraint_active);
  EXPECT_TRUE(o.on_edge);
  EXPECT_NEAR(o.error_bound_deg, 0.25, kDegreeRoundTrip);  // half a grid step
  EXPECT_EQ(o.points, 11);             // 10 .. 15 deg
  EXPECT_EQ(ActiveConstraint(o), "motor");
  EXPECT_FALSE(PrefactorFree(o).has_value());  // the formulas predict e_hat's own minimum
}

TEST_F(CellOptimaTest, MinimumBeyondTheRangeIsOnItsEdgeAndCellsWithoutAGaitAreLeftOut) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteGridSweep(store, "g");
  const std::vector<CellOptimum> optima = CellOptima(store, "g");
  ASSERT_EQ(optima.size(), 3u);  // m = 20 with the limited motor has no gait
  const CellOptimum& o = Find(optima, 20.0, false);
  EXPECT_NEAR(o.theta0_opt_deg, 25.0, kDegreeRoundTrip);
  EXPECT_NEAR(o.ehat_min, 5.0, kDegreeRoundTrip);
  EXPECT_TRUE(o.on_edge);
  EXPECT_FALSE(o.constraint_active);
  EXPECT_NEAR(o.error_bound_deg, 0.25, kDegreeRoundTrip);
  EXPECT_EQ(ActiveConstraint(o), "range");
  // Each cell is the store's: its id and key, and listed by its parameters' text.
  EXPECT_NE(optima[0].cell_id, optima[1].cell_id);
  EXPECT_NE(optima[0].cell_key, 0u);
  for (std::size_t i = 1; i < optima.size(); ++i) EXPECT_LT(ListingKey(optima[i - 1]), ListingKey(optima[i]));
}

TEST_F(CellOptimaTest, AdaptiveCellIsItsSearchsOptimum) {
  const spec::SweepSpec spec = spec::ParseSpec(kAdaptiveSpec, "planted-adaptive.toml", {});
  ASSERT_EQ(spec.total_points, 2u);
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  store.CreateSweep(testing::DoneSweepRow("a", spec));
  std::vector<store::RecordedSample> samples;
  std::vector<store::SearchRow> searches;
  for (std::uint64_t idx = 0; idx < spec.total_points; ++idx) {
    const spec::Point p = spec::PointAt(spec, idx);
    const double found_deg = kVertexDeg + static_cast<double>(idx);  // each search's optimum
    model::GaitParams at = p.gait;
    at.touchdown_angle_rad = model::DegToRad(found_deg);
    store::RecordedSample optimum = Sample(idx, p.params, at, model::SampleStatus::kOk, kMinimum, true);
    optimum.role = protocol::SampleRole::kOptimum;
    samples.push_back(optimum);
    model::GaitParams away = at;  // an evaluation the search made on the way
    away.touchdown_angle_rad = model::DegToRad(found_deg - 2);
    store::RecordedSample evaluation = Sample(idx, p.params, away, model::SampleStatus::kOk, kMinimum + 1, true);
    evaluation.role = protocol::SampleRole::kEvaluation;
    samples.push_back(evaluation);
    protocol::SearchOutcome outcome;
    outcome.status = model::OptimumStatus::kOk;
    outcome.theta0_opt_rad = at.touchdown_angle_rad;
    outcome.samples = 23 + static_cast<std::uint32_t>(idx);
    outcome.on_scan_edge = idx == 1;
    searches.push_back({idx, outcome, 0});
  }
  store.Record("a", {"worker", "host", "test"}, samples, searches);
  const std::vector<CellOptimum> optima = CellOptima(store, "a");
  ASSERT_EQ(optima.size(), 2u);
  for (const CellOptimum& o : optima) {
    const std::uint64_t idx = o.params.robot.mass_kg == 10.0 ? 0 : 1;
    EXPECT_TRUE(o.adaptive);
    EXPECT_NEAR(o.theta0_opt_deg, kVertexDeg + static_cast<double>(idx), kDegreeRoundTrip);
    EXPECT_EQ(o.ehat_min, kMinimum);  // the optimum's sample, not the evaluation's
    EXPECT_EQ(o.points, 23 + static_cast<int>(idx));
    EXPECT_EQ(o.error_bound_deg, 2 * 0.01);  // twice the search tolerance
    EXPECT_EQ(o.on_edge, idx == 1);
  }
}

// The planted apex eigenvalue falls linearly through +1 at kStableFromDeg, between the grid
// points 18.0 and 18.5, and stays above -1 up to the range's end: self-stable beyond it.
constexpr double kStableFromDeg = 18.2;
double PlantedEigenvalue(double theta_deg) { return 1.0 + (kStableFromDeg - theta_deg) / 10.0; }
// Linear interpolation of a linear |lambda| - 1 is exact up to the round-off of the grid
// angles (kDegreeRoundTrip) amplified by the ratio of the differences (O(1)): 1e-9 deg.
constexpr double kCrossingToleranceDeg = 1e-9;

void WriteStableSweep(store::ResultsStore& store, const std::string& id) {
  const spec::SweepSpec spec = spec::ParseSpec(kGridSpec, "planted.toml", {});
  store.CreateSweep(testing::DoneSweepRow(id, spec));
  std::vector<store::RecordedSample> batch;
  for (std::uint64_t idx = 0; idx < spec.total_points; ++idx) {
    const spec::Point p = spec::PointAt(spec, idx);
    const double theta = model::RadToDeg(p.gait.touchdown_angle_rad);
    const bool limited = p.params.motor.max_voltage_V.has_value();
    const bool saturates = limited && theta > kMotorLimitDeg + 1e-9;
    const model::SampleStatus status = saturates ? model::SampleStatus::kMotorSaturates : model::SampleStatus::kOk;
    store::RecordedSample s = Sample(idx, p.params, p.gait, status, Parabola(theta), !saturates);
    const double lambda = PlantedEigenvalue(theta);
    s.values[model::SampleFieldIndex("apex_eigenvalue")] = lambda;
    s.values[model::SampleFieldIndex("self_stable")] = std::abs(lambda) < 1.0 ? 1.0 : 0.0;
    s.values[model::SampleFieldIndex("stability_computed")] = 1.0;
    batch.push_back(s);
  }
  store.Record(id, {"worker", "host", "test"}, batch);
}

TEST_F(CellOptimaTest, StableBoundaryIsInterpolatedAndTheCheapestStableGridPointPriced) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteStableSweep(store, "s");
  const CellOptimum& o = Find(CellOptima(store, "s"), 10.0, false);
  ASSERT_TRUE(o.theta0_stable_from_deg.has_value());
  EXPECT_NEAR(*o.theta0_stable_from_deg, kStableFromDeg, kCrossingToleranceDeg);
  // The optimum (17.3 deg) is not self-stable: the cheapest stable grid point is the first one.
  ASSERT_TRUE(o.theta0_opt_stable_deg.has_value());
  EXPECT_NEAR(*o.theta0_opt_stable_deg, 18.5, kDegreeRoundTrip);
  EXPECT_NEAR(*o.ehat_opt_stable, Parabola(18.5), kCurvature * kDegreeRoundTrip);
  EXPECT_NEAR(*o.stable_premium_pct, 100.0 * (Parabola(18.5) / kMinimum - 1.0), 1e-9);  // ~1e-12 of round-off in e_hat ratios
  EXPECT_GT(*o.stable_premium_pct, 0.0);
}

TEST_F(CellOptimaTest, StableGaitsTheMotorCannotCompensateDoNotCount) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteStableSweep(store, "s");
  // The motor saturates above 15 deg, before the stable set starts at 18.2 deg.
  const CellOptimum& o = Find(CellOptima(store, "s"), 10.0, true);
  ASSERT_TRUE(o.theta0_stable_from_deg.has_value());
  EXPECT_NEAR(*o.theta0_stable_from_deg, kStableFromDeg, kCrossingToleranceDeg);
  EXPECT_FALSE(o.theta0_opt_stable_deg.has_value());
  EXPECT_FALSE(o.ehat_opt_stable.has_value());
  EXPECT_FALSE(o.stable_premium_pct.has_value());
}

TEST_F(CellOptimaTest, CellsWithoutEigenvaluesHaveNoStableQuantities) {
  store::ResultsStore store(db_, store::ResultsStore::Access::kWrite);
  WriteGridSweep(store, "g");  // lambda = 1 everywhere: never |lambda| < 1
  const CellOptimum& o = Find(CellOptima(store, "g"), 10.0, false);
  EXPECT_FALSE(o.theta0_stable_from_deg.has_value());
  EXPECT_FALSE(o.theta0_opt_stable_deg.has_value());
  EXPECT_FALSE(o.stable_premium_pct.has_value());
}

TEST(SetGridStabilityTest, StableFromTheFirstGridPointStartsAtTheGridsEdge) {
  // lambda through -1 (period doubling) at 22.5 deg: stable from the first point up to there.
  std::vector<StabilityPoint> pts;
  for (double t = 25.0; t >= 20.0; t -= 1.0) pts.push_back({t, 10.0 - t / 10.0, true, -0.5 - (t - 20.0) / 5.0});
  CellOptimum o;
  o.ehat_min = 7.0;
  SetGridStability(pts, o);
  ASSERT_TRUE(o.theta0_stable_from_deg.has_value());
  EXPECT_EQ(*o.theta0_stable_from_deg, 20.0);
  // e_hat falls with theta0: the cheapest stable point is the last stable one, 22 deg.
  EXPECT_EQ(*o.theta0_opt_stable_deg, 22.0);
  EXPECT_DOUBLE_EQ(*o.ehat_opt_stable, 7.8);
  EXPECT_NEAR(*o.stable_premium_pct, 100.0 * (7.8 / 7.0 - 1.0), 1e-12);  // one division's round-off
}

TEST(SetGridStabilityTest, AnUnstableNeighbourWithoutEigenvalueLeavesTheStablePoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<StabilityPoint> pts = {{10.0, 0.0, false, nan}, {11.0, 3.0, true, 0.5}, {12.0, 2.0, true, 1.5}};
  CellOptimum o;
  o.ehat_min = 2.0;
  SetGridStability(pts, o);
  ASSERT_TRUE(o.theta0_stable_from_deg.has_value());
  EXPECT_EQ(*o.theta0_stable_from_deg, 11.0);
  EXPECT_EQ(*o.theta0_opt_stable_deg, 11.0);
  EXPECT_DOUBLE_EQ(*o.stable_premium_pct, 50.0);
}

}  // namespace
}  // namespace hopsweep::analysis
