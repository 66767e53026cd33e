#include "client/cli/cli.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace hopsweep::client {
namespace {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

CliRun Hopsweep(std::vector<const char*> args) {
  args.insert(args.begin(), "hopsweep");
  std::ostringstream out, err;
  const int code = RunCli(static_cast<int>(args.size()), args.data(), out, err);
  return {code, out.str(), err.str()};
}

TEST(Cli, SampleJsonHasTheDocumentedKeys) {
  const CliRun run = Hopsweep({"sample", "--model", "slip", "--m", "10", "--k", "10000", "--L", "0.5",
                            "--h", "0.57", "--theta0", "15", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"status", "xdot0", "stance_time", "flight_time", "x_s", "x_f", "ldot_td",
                          "ldot_absmax", "e_s", "ehat", "v_peak", "feasible_td",
                          "feasible_stance"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["status"], "ok");
  EXPECT_EQ(json["theta0_deg"], 15.0);
  EXPECT_GT(json["ehat"].get<double>(), 0.0);
}

TEST(Cli, SampleTableIsReadable) {
  const CliRun run = Hopsweep({"sample", "--theta0", "15"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("energy per metre e_hat"), std::string::npos);
  EXPECT_NE(run.out.find("J/m"), std::string::npos);
  EXPECT_NE(run.out.find("defaults used"), std::string::npos);
}

TEST(Cli, OptimumReportsPredictionsAndDefaults) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--h", "0.7", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"theta0_opt_deg", "ehat_min", "theta0_eq40_deg", "theta0_eq41_deg",
                          "s_eq40", "theta0_consistent_deg"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_FALSE(json.contains("theta0_crit_sim_deg"));  // only with --vmax
  const auto defaults = json["defaults_used"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(defaults.begin(), defaults.end(), "m"), defaults.end());
  EXPECT_EQ(std::find(defaults.begin(), defaults.end(), "h"), defaults.end());
}

TEST(Cli, OptimumWithMotorLimitAddsCriticalAngles) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--ge", "20", "--vmax", "48", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"theta0_opt_unconstrained_deg", "theta0_crit_eq36_deg",
                          "theta0_crit_sim_deg"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_LT(json["theta0_opt_deg"].get<double>(), json["theta0_opt_unconstrained_deg"].get<double>());
}

struct BadCall {
  std::vector<const char*> args;
  std::string expected_in_message;
};

class CliRejects : public ::testing::TestWithParam<BadCall> {};

void PrintTo(const BadCall& call, std::ostream* os) {
  for (const char* arg : call.args) *os << arg << " ";
}

// One line naming the field, the value and the range; exit 2; nothing on stdout.
TEST_P(CliRejects, WithOneClearLineAndNoOutput) {
  const CliRun run = Hopsweep(GetParam().args);
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find(GetParam().expected_in_message), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, CliRejects,
    ::testing::Values(
        BadCall{{"sample", "--theta0", "85"}, "theta0 = 85 is not allowed: expected a value in (0, 80) deg"},
        BadCall{{"sample", "--theta0", "15", "--m", "-1"}, "m = -1 is not allowed"},
        BadCall{{"sample", "--theta0", "15", "--h", "0.4"}, "h = 0.4 is not allowed"},
        BadCall{{"sample", "--theta0", "15", "--model", "quad"}, "model = quad is not allowed: expected one of slip|full"},
        BadCall{{"sample", "--theta0", "15", "--rtol", "1"}, "rtol = 1 is not allowed: expected a value in [1e-14, 1e-3]"},
        BadCall{{"sample", "--theta0", "15", "--vmax", "0"}, "vmax = 0 is not allowed"},
        BadCall{{"sample", "--theta0", "abc"}, "--theta0"},
        BadCall{{"sample"}, "--theta0 is required"},
        BadCall{{"optimum", "--h", "0.01"}, "h = 0.01 is not allowed"},
        BadCall{{"frobnicate"}, "subcommand"}));

}  // namespace
}  // namespace hopsweep::client
