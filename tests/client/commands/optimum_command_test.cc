#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "client/cli/cli.h"
#include "tests/client/cli_run.h"
#include "core/model/optimum.h"
#include "core/model/units.h"

// `hopsweep optimum` (one robot) through the CLI: the cheapest self-stable gait and the
// stability boundary are those of model::FindOptimum, in degrees, and null without them.

namespace hopsweep::client {
namespace {

// The JSON carries doubles to 17 digits; degrees and percent go through one multiplication.
constexpr double kPrintedRelative = 1e-12;

using hopsweep::testing::CliRun;
using hopsweep::testing::Hopsweep;

TEST(OptimumCommand, StableQuantitiesAreTheModelsInDegrees) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--h", "0.57", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);

  model::HopperParams params;
  params.model.kind = model::ModelKind::kSlip;
  model::Workspace workspace;
  const model::OptimumResult r = model::FindOptimum(params, 0.57, workspace);
  ASSERT_TRUE(r.stable.has_value());
  ASSERT_TRUE(r.stable->theta0_stable_from_rad && r.stable->theta0_opt_stable_rad);
  const double from = *r.stable->theta0_stable_from_rad * model::kRadToDeg;
  const double opt = *r.stable->theta0_opt_stable_rad * model::kRadToDeg;
  EXPECT_NEAR(json["theta0_stable_from_deg"].get<double>(), from, kPrintedRelative * from);
  EXPECT_NEAR(json["theta0_opt_stable_deg"].get<double>(), opt, kPrintedRelative * opt);
  EXPECT_NEAR(json["ehat_opt_stable"].get<double>(), *r.stable->ehat_opt_stable_J_per_m,
              kPrintedRelative * *r.stable->ehat_opt_stable_J_per_m);
  EXPECT_NEAR(json["stable_premium_pct"].get<double>(), *r.stable->stable_premium_pct,
              kPrintedRelative * *r.stable->stable_premium_pct);
  EXPECT_NEAR(json["apex_eigenvalue_at_opt"].get<double>(), r.at_optimum.apex_eigenvalue,
              kPrintedRelative * r.at_optimum.apex_eigenvalue);
  // The Fig. 3 robot's optimum is not self-stable (docs/validation.md §9): stability costs.
  EXPECT_GT(json["apex_eigenvalue_at_opt"].get<double>(), 1.0);
  EXPECT_EQ(json["self_stable_at_opt"], false);
  EXPECT_GT(json["theta0_opt_stable_deg"].get<double>(), json["theta0_opt_deg"].get<double>());
  EXPECT_GT(json["stable_premium_pct"].get<double>(), 0.0);
}

TEST(OptimumCommand, AStableOptimumCostsNothing) {
  // Table 1's light, stiff robot is self-stable at its optimum (docs/validation.md §9).
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--m", "5", "--k", "20000", "--h", "0.7", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["self_stable_at_opt"], true);
  EXPECT_EQ(json["theta0_opt_stable_deg"], json["theta0_opt_deg"]);
  EXPECT_EQ(json["stable_premium_pct"], 0.0);
  EXPECT_LT(json["theta0_stable_from_deg"].get<double>(), json["theta0_opt_deg"].get<double>());
}

TEST(OptimumCommand, StabilityOffLeavesTheStableFieldsNull) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--stability", "false", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_TRUE(json["theta0_opt_deg"].is_number());
  for (const char* key : {"apex_eigenvalue_at_opt", "self_stable_at_opt", "theta0_stable_from_deg", "theta0_opt_stable_deg", "ehat_opt_stable",
                          "stable_premium_pct"}) {
    EXPECT_TRUE(json[key].is_null()) << key;
  }
}

TEST(OptimumCommand, NoFeasibleStableGaitUnderFig6sMotor) {
  // g_e = 20 rad/m, V_max = 48 V: theta0,crit (13.8 deg) lies below the boundary (18.8 deg).
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--ge", "20", "--vmax", "48", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_TRUE(json["theta0_stable_from_deg"].is_number());
  EXPECT_TRUE(json["theta0_opt_stable_deg"].is_null());
  EXPECT_TRUE(json["stable_premium_pct"].is_null());
}

TEST(OptimumCommand, TableHasTheStableLines) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("cheapest self-stable theta0"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("premium over the optimum"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace hopsweep::client
