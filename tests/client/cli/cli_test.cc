#include "client/cli/cli.h"
#include "tests/client/cli_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_tolerances.h"

namespace hopsweep::client {
namespace {

using testing::kRoundOff;

using hopsweep::testing::CliRun;
using hopsweep::testing::Hopsweep;

// The robot the flags default to (the paper's Sec. V robot) and g.
constexpr double kM = 10.0, kK = 10000.0, kL = 0.5, kG = 9.81;

nlohmann::json Json(const CliRun& run) { return nlohmann::json::parse(run.out); }

TEST(Cli, SampleJsonHoldsTheGaitsOwnIdentities) {
  const CliRun run = Hopsweep({"sample", "--model", "slip", "--m", "10", "--k", "10000", "--L", "0.5",
                            "--h", "0.57", "--theta0", "15", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = Json(run);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["theta0_deg"], 15.0);
  const double theta0 = 15.0 * testing::kDeg;
  // The stance spans the chord of the leg's arc, and e_hat bills e_s per stride.
  EXPECT_NEAR(j["x_s"].get<double>(), 2 * kL * std::sin(theta0), kRoundOff);
  EXPECT_NEAR(j["ehat"].get<double>(), j["e_s"].get<double>() / (j["x_s"].get<double>() + j["x_f"].get<double>()),
              kRoundOff * j["ehat"].get<double>());
  EXPECT_NEAR(j["x_f"].get<double>(), j["xdot0"].get<double>() * j["flight_time"].get<double>(), kRoundOff);
  // The flight is ballistic (solved in closed form): the touchdown state carries the apex's
  // energy, m g h + m xdot0^2 / 2 = m g L cos theta0 + m (ldot^2 + L^2 thetadot^2) / 2.
  const double xdot0 = j["xdot0"].get<double>(), ldot = j["ldot_td"].get<double>(), thetadot = j["thetadot_td"].get<double>();
  const double apex = kG * 0.57 + xdot0 * xdot0 / 2;
  EXPECT_NEAR(kG * kL * std::cos(theta0) + (ldot * ldot + kL * kL * thetadot * thetadot) / 2, apex, kRoundOff * apex);
  // SLIP's stance is symmetric about mid-stance: the leg is fastest at touchdown (and liftoff).
  EXPECT_NEAR(j["ldot_absmax"].get<double>(), std::abs(ldot), kRoundOff);
}

TEST(Cli, SampleTableShowsTheJsonsValues) {
  const CliRun table = Hopsweep({"sample", "--theta0", "15"});
  const CliRun json = Hopsweep({"sample", "--theta0", "15", "--json"});
  ASSERT_EQ(table.code, 0) << table.err;
  ASSERT_EQ(json.code, 0) << json.err;
  char ehat[32];
  std::snprintf(ehat, sizeof ehat, "%.10g J/m", Json(json)["ehat"].get<double>());
  EXPECT_NE(table.out.find("energy per metre e_hat"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find(ehat), std::string::npos) << ehat << " in\n" << table.out;
  EXPECT_NE(table.out.find("defaults used"), std::string::npos);
}

TEST(Cli, OptimumSitsAtAMinimumBesideTheClosedFormFormulas) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--h", "0.7", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = Json(run);
  // Eq. (41) and its relatives: c (m g h_d / (k L^2))^(1/4), h_d = h - L.
  const double an_deg = std::pow(kM * kG * (0.7 - kL) / (kK * kL * kL), 0.25) / testing::kDeg;
  EXPECT_NEAR(j["theta0_eq40_deg"].get<double>(), an_deg, testing::kSameFormulaRelative * an_deg);
  EXPECT_NEAR(j["theta0_eq41_deg"].get<double>(), 1.2 * an_deg, testing::kSameFormulaRelative * an_deg);
  EXPECT_NEAR(j["theta0_eq40_printed_deg"].get<double>(), 0.9824 * an_deg, testing::kSameFormulaRelative * an_deg);
  EXPECT_NEAR(j["theta0_consistent_deg"].get<double>(), std::pow(testing::kPi * testing::kPi / 18, 0.25) * an_deg,
              testing::kSameFormulaRelative * an_deg);
  const double opt = j["theta0_opt_deg"].get<double>();
  // s of two ~20 deg angles that agree with these to kSameFormulaRelative: 1e-12 % points.
  EXPECT_NEAR(j["s_eq41"].get<double>(), 100 * (opt - 1.2 * an_deg) / opt, 1e-10);
  // e_hat at the optimum is below e_hat a tenth of a degree either side of it.
  for (double step : {-0.1, 0.1}) {
    const std::string theta = std::to_string(opt + step);
    const CliRun side = Hopsweep({"sample", "--model", "slip", "--h", "0.7", "--theta0", theta.c_str(), "--json"});
    ASSERT_EQ(side.code, 0) << side.err;
    EXPECT_GT(Json(side)["ehat"].get<double>(), j["ehat_min"].get<double>()) << theta;
  }
  EXPECT_FALSE(j.contains("theta0_crit_sim_deg"));  // only with --vmax
  const auto defaults = j["defaults_used"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(defaults.begin(), defaults.end(), "m"), defaults.end());
  EXPECT_EQ(std::find(defaults.begin(), defaults.end(), "h"), defaults.end());
}

TEST(Cli, OptimumWithMotorLimitStopsAtTheCriticalAngle) {
  const CliRun run = Hopsweep({"optimum", "--model", "slip", "--ge", "20", "--vmax", "48", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = Json(run);
  // Eqs. (36) + (48): the largest theta0 whose touchdown leg speed (2 L sqrt(k/m) / pi) theta0^2
  // + sqrt(2 g h_d) the motor still compensates, V_max g_e k_m / (b r + (g_e k_m)^2).
  const double gk = 20 * 0.04, compensable = 48 * gk / (5 * 4 + gk * gk);
  const double crit = std::sqrt((compensable - std::sqrt(2 * kG * (0.57 - kL))) * testing::kPi /
                                (2 * kL * std::sqrt(kK / kM))) / testing::kDeg;
  EXPECT_NEAR(j["theta0_crit_eq36_deg"].get<double>(), crit, testing::kSameFormulaRelative * crit);
  EXPECT_TRUE(j["motor_constraint_active"].get<bool>());
  EXPECT_LT(j["theta0_opt_deg"].get<double>(), j["theta0_opt_unconstrained_deg"].get<double>());
  // The limited optimum is theta0,crit itself (the whole-stance test's crossing).
  EXPECT_EQ(j["theta0_opt_deg"].get<double>(), j["theta0_crit_sim_deg"].get<double>());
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
