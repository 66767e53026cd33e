#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "client/cli/cli.h"
#include "tests/client/cli_run.h"

// `hopsweep sample` through the CLI: the self-stability fields are a JSON boolean and a
// number, null where no eigenvalue was computed, and the table names them.

namespace hopsweep::client {
namespace {

using hopsweep::testing::CliRun;
using hopsweep::testing::Hopsweep;

TEST(SampleCommand, SelfStableIsABooleanThatAgreesWithTheEigenvalue) {
  // Two angles of the paper's robot at h = 0.57 m either side of its stability boundary
  // (docs/validation.md §9: self-stable from ~24 deg on): one of each kind must come out.
  int stable = 0, unstable = 0;
  for (const char* theta : {"12", "35"}) {
    const CliRun run = Hopsweep({"sample", "--model", "slip", "--theta0", theta, "--json"});
    ASSERT_EQ(run.code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);
    ASSERT_TRUE(json["self_stable"].is_boolean()) << json["self_stable"];
    ASSERT_TRUE(json["apex_eigenvalue"].is_number()) << json["apex_eigenvalue"];
    EXPECT_EQ(json["stability_computed"], true);
    const bool expected = std::abs(json["apex_eigenvalue"].get<double>()) < 1.0;
    EXPECT_EQ(json["self_stable"].get<bool>(), expected) << "theta0 " << theta;
    (expected ? stable : unstable)++;
  }
  EXPECT_EQ(stable, 1);
  EXPECT_EQ(unstable, 1);
}

TEST(SampleCommand, StabilityOffLeavesTheEigenvalueNull) {
  const CliRun run = Hopsweep({"sample", "--model", "slip", "--theta0", "20", "--stability", "false", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["status"], "ok");
  EXPECT_TRUE(json["apex_eigenvalue"].is_null());
  EXPECT_TRUE(json["self_stable"].is_null());
  EXPECT_EQ(json["stability_computed"], false);
}

TEST(SampleCommand, NoGaitLeavesTheEigenvalueNull) {
  // 79 deg at h = 0.57 m, L = 0.5 m: the foot would touch down below the ground's level.
  const CliRun run = Hopsweep({"sample", "--model", "slip", "--theta0", "79", "--json"});
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_NE(json["status"], "ok");
  EXPECT_TRUE(json["apex_eigenvalue"].is_null());
  EXPECT_TRUE(json["self_stable"].is_null());
}

TEST(SampleCommand, TableShowsTheStabilityLines) {
  const CliRun run = Hopsweep({"sample", "--model", "slip", "--theta0", "20"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("apex return-map eigenvalue"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("self-stable (|eigenvalue| < 1)"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace hopsweep::client
