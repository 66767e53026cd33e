#include "core/spec/sweep_spec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/spec/axis_values.h"
#include "core/spec/job_plan.h"
#include "core/spec/spec_error.h"
#include "tests/test_tolerances.h"

namespace hopsweep::spec {
namespace {

using hopsweep::testing::kDeg;
using hopsweep::testing::kRoundOff;

std::string Example(const std::string& name) {
  return std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + name;
}

SweepSpec Parse(const std::string& text, const SpecLimits& limits = {}) {
  return ParseSpec(text, "t.toml", limits);
}

// The message of the SpecError that parsing `text` throws; fails the test if it does not.
std::string ErrorOf(const std::string& text, const SpecLimits& limits = {}) {
  try {
    Parse(text, limits);
  } catch (const SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

// The key of the SpecError that parsing `text` throws.
std::string ErrorKeyOf(const std::string& text, const SpecLimits& limits = {}) {
  try {
    Parse(text, limits);
  } catch (const SpecError& e) {
    return e.key();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

std::uint64_t ValuesHeld(const SweepSpec& spec) {
  std::uint64_t n = 0;
  for (const Axis& axis : spec.axes) n += axis.size();
  return n;
}

// ---------------------------------------------------------------------------------------------
// The example specs.

TEST(ExampleSpecs, Fig3ParsesWithItsSizeNameAndLine) {
  const SweepSpec spec = LoadSpecFile(Example("paper-fig3.toml"), {});
  EXPECT_EQ(spec.name, "paper-fig3");
  EXPECT_EQ(spec.total_points, 204u);
  EXPECT_EQ(Theta0Count(spec), 51u);
  EXPECT_EQ(spec.source, Example("paper-fig3.toml"));
  std::ifstream in(Example("paper-fig3.toml"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(spec.text, text.str());  // the spec as given, for workers and the store
}

TEST(ExampleSpecs, Table1ParsesWithItsSizeNameAndLine) {
  const SweepSpec spec = LoadSpecFile(Example("paper-table1.toml"), {});
  EXPECT_EQ(spec.name, "paper-table1");
  EXPECT_EQ(spec.total_points, 732u);
  EXPECT_EQ(Theta0Count(spec), 61u);
}

TEST(ExampleSpecs, Fig6ParsesWithItsSizeNameAndLine) {
  const SweepSpec spec = LoadSpecFile(Example("paper-fig6.toml"), {});
  EXPECT_EQ(spec.name, "paper-fig6");
  EXPECT_EQ(spec.total_points, 202u);
  EXPECT_EQ(Theta0Count(spec), 101u);
}

// ---------------------------------------------------------------------------------------------
// Decoding points.

TEST(PointAt, Fig3FirstPointHasTheSpecValues) {
  const SweepSpec spec = LoadSpecFile(Example("paper-fig3.toml"), {});
  const Point p = PointAt(spec, 0);
  EXPECT_EQ(p.params.model.kind, model::ModelKind::kSlip);
  EXPECT_EQ(p.params.model.touchdown, model::TouchdownKind::kMatched);
  EXPECT_EQ(p.params.robot.mass_kg, 10.0);
  EXPECT_EQ(p.params.robot.stiffness_N_per_m, 10000.0);
  EXPECT_EQ(p.params.robot.leg_length_m, 0.5);
  EXPECT_EQ(p.params.robot.body_inertia_kg_m2, 0.5);
  EXPECT_EQ(p.params.robot.leg_inertia_kg_m2, 0.05);
  EXPECT_EQ(p.params.robot.damping_N_s_per_m, 5.0);
  EXPECT_EQ(p.params.motor.torque_constant_Nm_per_A, 0.04);
  EXPECT_EQ(p.params.motor.transmission_rad_per_m, 50.0);
  EXPECT_EQ(p.params.motor.resistance_ohm, 4.0);
  EXPECT_FALSE(p.params.motor.max_voltage_V.has_value());
  EXPECT_EQ(p.params.solver.rtol, 1e-10);
  EXPECT_EQ(p.gait.apex_height_m, 0.57);
  EXPECT_NEAR(p.gait.touchdown_angle_rad, 5.0 * kDeg, kRoundOff);
  EXPECT_EQ(p.cell, 0u);
}

TEST(PointAt, Theta0IsTheFastestDigit) {
  const SweepSpec spec = LoadSpecFile(Example("paper-fig3.toml"), {});
  const Point a = PointAt(spec, 0);
  const Point b = PointAt(spec, 1);
  EXPECT_NEAR(b.gait.touchdown_angle_rad - a.gait.touchdown_angle_rad, 0.5 * kDeg, kRoundOff);
  // Nothing else moves.
  EXPECT_EQ(b.gait.apex_height_m, a.gait.apex_height_m);
  EXPECT_EQ(b.params.model.kind, a.params.model.kind);
  EXPECT_EQ(b.params.robot.mass_kg, a.params.robot.mass_kg);
  EXPECT_EQ(b.cell, a.cell);
  // The end of the first line is the last theta0, still in cell 0.
  const Point end = PointAt(spec, 50);
  EXPECT_NEAR(end.gait.touchdown_angle_rad, 30.0 * kDeg, kRoundOff);
  EXPECT_EQ(end.gait.apex_height_m, 0.57);
  EXPECT_EQ(end.cell, 0u);
}

TEST(PointAt, Fig3NextLineIsTheNextApexHeightThenTheNextModel) {
  // Decode order: model, touchdown, rows, motor, m, k, L, Ib, Il, b, g, h, theta0. In Fig. 3
  // only model (2), h (2) and theta0 (51) vary, so h is the digit after theta0.
  const SweepSpec spec = LoadSpecFile(Example("paper-fig3.toml"), {});
  const Point p51 = PointAt(spec, 51);
  EXPECT_EQ(p51.params.model.kind, model::ModelKind::kSlip);
  EXPECT_EQ(p51.gait.apex_height_m, 0.70);
  EXPECT_NEAR(p51.gait.touchdown_angle_rad, 5.0 * kDeg, kRoundOff);
  EXPECT_EQ(p51.cell, 1u);

  const Point p102 = PointAt(spec, 102);
  EXPECT_EQ(p102.params.model.kind, model::ModelKind::kFull);
  EXPECT_EQ(p102.gait.apex_height_m, 0.57);
  EXPECT_NEAR(p102.gait.touchdown_angle_rad, 5.0 * kDeg, kRoundOff);
  EXPECT_EQ(p102.cell, 2u);

  const Point last = PointAt(spec, 203);
  EXPECT_EQ(last.params.model.kind, model::ModelKind::kFull);
  EXPECT_EQ(last.gait.apex_height_m, 0.70);
  EXPECT_NEAR(last.gait.touchdown_angle_rad, 30.0 * kDeg, kRoundOff);
  EXPECT_EQ(last.cell, 3u);
}

TEST(PointAt, CellIsTheIndexOfTheTheta0Line) {
  const SweepSpec spec = LoadSpecFile(Example("paper-table1.toml"), {});
  for (std::uint64_t i = 0; i < spec.total_points; ++i) {
    ASSERT_EQ(PointAt(spec, i).cell, i / 61) << "index " << i;
  }
}

TEST(PointAt, Table1RowsSetMassAndStiffnessTogether) {
  const SweepSpec spec = LoadSpecFile(Example("paper-table1.toml"), {});
  const double rows[6][2] = {{5, 4000}, {5, 20000}, {20, 10000}, {20, 20000}, {30, 15000},
                             {30, 20000}};
  for (int model_i = 0; model_i < 2; ++model_i) {
    for (int r = 0; r < 6; ++r) {
      for (std::uint64_t t : {0u, 60u}) {
        const std::uint64_t index = (static_cast<std::uint64_t>(model_i) * 6 + r) * 61 + t;
        const Point p = PointAt(spec, index);
        SCOPED_TRACE("index " + std::to_string(index));
        EXPECT_EQ(p.params.model.kind, model_i == 0 ? model::ModelKind::kSlip
                                                    : model::ModelKind::kFull);
        EXPECT_EQ(p.params.robot.mass_kg, rows[r][0]);
        EXPECT_EQ(p.params.robot.stiffness_N_per_m, rows[r][1]);
        EXPECT_EQ(p.params.robot.leg_length_m, 0.5);
        EXPECT_EQ(p.gait.apex_height_m, 0.7);
        EXPECT_NEAR(p.gait.touchdown_angle_rad, (t == 0 ? 5.0 : 35.0) * kDeg, kRoundOff);
      }
    }
  }
}

TEST(PointAt, Fig6HasALimitedAndAnUnlimitedMotor) {
  const SweepSpec spec = LoadSpecFile(Example("paper-fig6.toml"), {});
  const Point limited = PointAt(spec, 0);
  ASSERT_TRUE(limited.params.motor.max_voltage_V.has_value());
  EXPECT_EQ(*limited.params.motor.max_voltage_V, 48.0);
  EXPECT_EQ(limited.params.motor.transmission_rad_per_m, 20.0);
  EXPECT_EQ(limited.params.model.kind, model::ModelKind::kSlip);
  EXPECT_TRUE(PointAt(spec, 100).params.motor.max_voltage_V.has_value());

  const Point unlimited = PointAt(spec, 101);
  EXPECT_FALSE(unlimited.params.motor.max_voltage_V.has_value());
  EXPECT_EQ(unlimited.params.motor.transmission_rad_per_m, 20.0);
  EXPECT_EQ(unlimited.params.motor.torque_constant_Nm_per_A, 0.04);
  EXPECT_EQ(unlimited.params.motor.resistance_ohm, 4.0);
  EXPECT_NEAR(unlimited.gait.touchdown_angle_rad, 5.0 * kDeg, kRoundOff);
  EXPECT_EQ(unlimited.cell, 1u);
}

TEST(PointAt, HundredMillionPointGridIsLazy) {
  const std::string text = R"(name = "huge"
[robot]
m = { linspace = [5.0, 50.0, 1000] }
k = { linspace = [1000.0, 50000.0, 1000] }
h = 0.57
theta0 = { linspace = [5.0, 30.0, 100] }
)";
  SpecLimits limits;
  limits.max_points = 100'000'000;
  const SweepSpec spec = Parse(text, limits);
  EXPECT_EQ(spec.total_points, 100'000'000u);
  EXPECT_EQ(Theta0Count(spec), 100u);
  // Only the axes are held: 1000 + 1000 + 1 + 100 values, not 1e8 points.
  EXPECT_EQ(ValuesHeld(spec), 2101u);

  const Point last = PointAt(spec, spec.total_points - 1);
  EXPECT_EQ(last.params.robot.mass_kg, 50.0);
  EXPECT_EQ(last.params.robot.stiffness_N_per_m, 50000.0);
  EXPECT_NEAR(last.gait.touchdown_angle_rad, 30.0 * kDeg, kRoundOff);
  EXPECT_EQ(last.cell, 1'000'000u - 1);

  // A point in the middle: m index 123, k index 456, theta0 index 78.
  const Point mid = PointAt(spec, 123u * 100'000u + 456u * 100u + 78u);
  // kRoundOff is relative: scaled by each axis's largest value (50 kg, 50000 N/m).
  EXPECT_NEAR(mid.params.robot.mass_kg, 5.0 + 123.0 * 45.0 / 999.0, kRoundOff * 50.0);
  EXPECT_NEAR(mid.params.robot.stiffness_N_per_m, 1000.0 + 456.0 * 49000.0 / 999.0,
              kRoundOff * 50000.0);
  EXPECT_NEAR(mid.gait.touchdown_angle_rad, (5.0 + 78.0 * 25.0 / 99.0) * kDeg, kRoundOff);
  EXPECT_EQ(mid.cell, 123u * 1000u + 456u);
}

TEST(PointAt, OneAboveTheCapIsRejected) {
  const std::string text = R"(name = "huge"
[robot]
m = { linspace = [5.0, 50.0, 1000] }
k = { linspace = [1000.0, 50000.0, 1000] }
h = 0.57
theta0 = { linspace = [5.0, 30.0, 100] }
)";
  SpecLimits limits;
  limits.max_points = 100'000'000 - 1;
  EXPECT_EQ(ErrorKeyOf(text, limits), "(grid)");
}

// ---------------------------------------------------------------------------------------------
// Rejections.

TEST(SpecRejects, UnknownTopLevelKey) {
  EXPECT_EQ(ErrorOf("name = \"t\"\ncolour = \"red\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n"),
            "t.toml:2: colour = \"red\": unknown key (allowed: name, description, model, "
            "touchdown, robot, motor, rows, solver, optimize, verify)");
}

TEST(SpecVerify, FractionIsReadAndDefaultsToNone) {
  const std::string base = "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n";
  EXPECT_EQ(ParseSpec(base, "t.toml", {}).verify_fraction, 0.0);
  EXPECT_EQ(ParseSpec(base + "[verify]\nfraction = 0.01\n", "t.toml", {}).verify_fraction, 0.01);
}

TEST(SpecRejects, VerifyFractionOutsideZeroToOne) {
  const std::string base = "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[verify]\n";
  EXPECT_EQ(ErrorOf(base + "fraction = 1.5\n"), "t.toml:6: verify.fraction = 1.5: out of range: 0 to 1");
  EXPECT_EQ(ErrorOf(base + "fraction = -0.1\n"), "t.toml:6: verify.fraction = -0.1: out of range: 0 to 1");
  EXPECT_EQ(ErrorKeyOf(base + "share = 0.1\n"), "verify.share");
}

TEST(SpecRejects, UnknownRobotKey) {
  EXPECT_EQ(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\nmass = 10\n"),
            "t.toml:5: robot.mass = 10: unknown key (allowed: m, k, L, Ib, Il, b, g, h, theta0)");
}

TEST(SpecRejects, UnknownMotorAndSolverKeys) {
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[motor]\nkv = 3.0\n"),
            "motor.kv");
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[solver]\natol = 1e-9\n"),
            "solver.atol");
}

TEST(SpecRejects, StringWhereANumberIsExpected) {
  const std::string message = ErrorOf("name = \"t\"\n[robot]\nm = \"ten\"\nh = 0.57\ntheta0 = 10.0\n");
  EXPECT_NE(message.find("t.toml:3: robot.m = \"ten\": expected a number"), std::string::npos)
      << message;
  const std::string in_list =
      ErrorOf("name = \"t\"\n[robot]\nh = [0.57, \"high\"]\ntheta0 = 10.0\n");
  EXPECT_NE(in_list.find("t.toml:3: robot.h = \"high\": expected a number"), std::string::npos)
      << in_list;
}

TEST(SpecRejects, BadLabel) {
  const std::string message =
      ErrorOf("name = \"t\"\nmodel = [\"slip\", \"rigid\"]\n[robot]\nh = 0.57\ntheta0 = 10.0\n");
  EXPECT_EQ(message, "t.toml:2: model = \"rigid\": expected one of slip|full");
}

TEST(SpecRejects, OutOfRangeValueReusesTheModelMessage) {
  const std::string message = ErrorOf("name = \"t\"\n[robot]\nm = -3\nh = 0.57\ntheta0 = 10.0\n");
  EXPECT_EQ(message, "t.toml:3: robot.m: m = -3 is not allowed: expected a finite value > 0 kg");
}

TEST(SpecRejects, OutOfRangeMotorValueReusesTheModelMessage) {
  const std::string message = ErrorOf(
      "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[[motor]]\nvmax = 48.0\n[[motor]]\n"
      "vmax = -1.0\n");
  EXPECT_NE(message.find("vmax = -1 is not allowed: expected a finite value > 0 V"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("motor"), std::string::npos) << message;
}

// The value that is out of range must be the one named, with its own line, whatever axes come
// before it in the decode order and whatever their first values are.
TEST(SpecRejects, OutOfRangeValueIsBlamedOnItsOwnKeyAndLine) {
  // robot.m is valid; robot.k (line 4) is not.
  const std::string k_bad = "name = \"t\"\n[robot]\nm = 10.0\nk = -1.0\nh = 0.57\ntheta0 = 10.0\n";
  EXPECT_EQ(ErrorOf(k_bad), "t.toml:4: robot.k: k = -1 is not allowed: expected a finite value > 0 N/m");
  // A model axis before the robot table must not take the blame for robot.m (line 4).
  const std::string m_bad =
      "name = \"t\"\nmodel = [\"slip\", \"full\"]\n[robot]\nm = -3\nh = 0.57\ntheta0 = 10.0\n";
  const std::string message = ErrorOf(m_bad);
  EXPECT_EQ(ErrorKeyOf(m_bad), "robot.m");
  EXPECT_NE(message.find("t.toml:4: robot.m"), std::string::npos) << message;
  EXPECT_NE(message.find("m = -3 is not allowed"), std::string::npos) << message;
  // A single theta0 of 80 deg (line 4) must not be blamed on robot.h (line 3).
  const std::string theta_bad = "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 80.0\n";
  EXPECT_EQ(ErrorKeyOf(theta_bad), "robot.theta0");
  EXPECT_NE(ErrorOf(theta_bad).find("t.toml:4: robot.theta0"), std::string::npos)
      << ErrorOf(theta_bad);
}

TEST(SpecRejects, OutOfRangeSolverValueIsBlamedOnTheSolverKey) {
  const std::string text =
      "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[solver]\nrtol = 0.5\n";
  const std::string message = ErrorOf(text);
  EXPECT_NE(message.find("rtol = 0.5 is not allowed"), std::string::npos) << message;
  EXPECT_EQ(ErrorKeyOf(text), "solver.rtol") << message;
}

TEST(SpecRejects, EmptyAxis) {
  EXPECT_EQ(ErrorOf("name = \"t\"\n[robot]\nh = []\ntheta0 = 10.0\n"),
            "t.toml:3: robot.h = [...]: empty axis: give at least one value");
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\nmodel = []\n[robot]\nh = 0.57\ntheta0 = 10.0\n"), "model");
}

TEST(SpecRejects, RangeWithToBelowFrom) {
  EXPECT_EQ(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { from = 30.0, to = 5.0, step = 0.5 }\n"),
            "t.toml:4: robot.theta0 = {...}: 'to' must be >= 'from'");
}

TEST(SpecRejects, RangeWithoutStepOrWithBadStep) {
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { from = 5.0, to = 30.0 }\n")
                .find("range needs 'step'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { from = 5.0, to = 30.0, step = 0 }\n")
                .find("step must be > 0"),
            std::string::npos);
}

TEST(SpecRejects, Theta0At80Degrees) {
  const std::string message =
      ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { from = 60.0, to = 80.0, step = 1.0 }\n");
  EXPECT_EQ(message,
            "t.toml:4: robot.theta0: theta0 = 80 is not allowed: expected a value in (0, 80) deg");
}

TEST(SpecRejects, MissingName) {
  EXPECT_EQ(ErrorOf("[robot]\nh = 0.57\ntheta0 = 10.0\n"),
            "t.toml:1: name: missing: every sweep needs a name");
  EXPECT_EQ(ErrorKeyOf("name = \"\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n"), "name");
  const std::string long_name(65, 'x');
  EXPECT_EQ(ErrorKeyOf("name = \"" + long_name + "\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n"), "name");
  EXPECT_NO_THROW(Parse("name = \"" + long_name.substr(1) + "\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n"));
  EXPECT_EQ(ErrorOf("name = 7\n[robot]\nh = 0.57\ntheta0 = 10.0\n"),
            "t.toml:1: name = 7: expected a string");
}

TEST(SpecRejects, SolverChoiceListIsNotSilentlyCutToItsFirstValue) {
  // The solver table is not an axis: a list of integrators must be rejected, or swept, but
  // never quietly reduced to its first entry.
  const std::string text =
      "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[solver]\nintegrator = [\"arkode\", \"cvode\"]\n";
  try {
    const SweepSpec spec = Parse(text);
    EXPECT_EQ(spec.total_points, 2u) << "the second integrator was dropped";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "solver.integrator") << e.what();
  }
  // A single choice is fine.
  const SweepSpec cvode = Parse(
      "name = \"t\"\n[robot]\nh = 0.57\ntheta0 = 10.0\n[solver]\nintegrator = \"cvode\"\n"
      "method = \"bracketing\"\n");
  EXPECT_EQ(PointAt(cvode, 0).params.solver.integrator, model::IntegratorKind::kCvodeAdams);
  EXPECT_EQ(PointAt(cvode, 0).params.solver.method, model::GaitMethod::kBracketing);
}

TEST(SpecRejects, MissingTheta0) {
  EXPECT_EQ(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\n"),
            "t.toml: robot.theta0: missing: give the touchdown angles to sweep (deg), or \"optimize\"");
}

TEST(SpecRejects, MissingApexHeight) {
  EXPECT_EQ(ErrorOf("name = \"t\"\n[robot]\ntheta0 = 10.0\n"),
            "t.toml: robot.h: missing: give the apex height(s), m");
  // Rows that each give h stand in for robot.h; rows that do not, do not.
  EXPECT_NO_THROW(Parse("name = \"t\"\n[[rows]]\nh = 0.6\n[[rows]]\nh = 0.7\n[robot]\ntheta0 = 10.0\n"));
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[[rows]]\nh = 0.6\n[[rows]]\nm = 7.0\n[robot]\ntheta0 = 10.0\n"),
            "robot.h");
}

TEST(SpecRejects, ApexHeightTooLowAtTheGridCorner) {
  // L cos(5 deg) = 0.498097 m > 0.45 m: no flight phase at the smallest theta0.
  const std::string message = ErrorOf(
      "name = \"t\"\n[robot]\nL = 0.5\nh = [0.45, 0.6]\ntheta0 = { from = 5.0, to = 30.0, step = 0.5 }\n");
  EXPECT_NE(message.find("t.toml:4: robot.h: h = 0.45 is not allowed: expected a value > L "
                         "cos(theta0) = 0.498097 m"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("grid corner"), std::string::npos) << message;
  // The same heights are fine where every theta0 is large enough: L cos(30 deg) = 0.433 m.
  EXPECT_NO_THROW(Parse("name = \"t\"\n[robot]\nL = 0.5\nh = [0.45, 0.6]\ntheta0 = [30.0, 40.0]\n"));
  // The longest leg decides: L cos(5 deg) for L = 0.55 is 0.548 m > 0.5 m.
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[robot]\nL = [0.4, 0.55]\nh = 0.5\ntheta0 = 5.0\n"), "robot.h");
  EXPECT_NO_THROW(Parse("name = \"t\"\n[robot]\nL = [0.4, 0.45]\nh = 0.5\ntheta0 = 5.0\n"));
  // A row's own h is checked too.
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[[rows]]\nh = 0.6\n[[rows]]\nh = 0.45\n[robot]\ntheta0 = 5.0\n"),
            "robot.h");
}

TEST(SpecRejects, GridOverTheCap) {
  const std::string text =
      "name = \"t\"\n[robot]\nh = [0.57, 0.7]\ntheta0 = { from = 5.0, to = 30.0, step = 0.5 }\n";
  SpecLimits limits;
  limits.max_points = 101;
  EXPECT_EQ(ErrorOf(text, limits),
            "t.toml: (grid): has more than the cap of 101 points (raise it with --max-points)");
  limits.max_points = 102;  // exactly at the cap
  EXPECT_EQ(Parse(text, limits).total_points, 102u);
}

TEST(SpecRejects, GridWhoseSizeOverflows64BitsIsOverTheCap) {
  // 1e5^4 = 1e20 points > 2^64: the product must not wrap around to a small number.
  const std::string text = R"(name = "t"
[robot]
m = { linspace = [1.0, 2.0, 100000] }
k = { linspace = [1000.0, 2000.0, 100000] }
b = { linspace = [0.0, 1.0, 100000] }
g = { linspace = [9.0, 10.0, 100000] }
h = 0.57
theta0 = 10.0
)";
  SpecLimits limits;
  limits.max_points = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(ErrorKeyOf(text, limits), "(grid)");
}

TEST(SpecRejects, AxisWithMoreValuesThanTheAxisCap) {
  SpecLimits limits;
  limits.max_axis_values = 3;
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { from = 5.0, to = 30.0, step = 0.5 }\n",
                    limits)
                .find("more than 3 values on one axis"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { linspace = [5.0, 30.0, 4] }\n", limits)
                .find("more than 3 values on one axis"),
            std::string::npos);
  // An explicit list is an axis too ("no single axis may list more values than this").
  EXPECT_EQ(ErrorKeyOf("name = \"t\"\n[robot]\nh = [0.6, 0.61, 0.62, 0.63]\ntheta0 = 10.0\n", limits),
            "robot.h");
}

TEST(SpecRejects, TomlSyntaxErrorWithItsLine) {
  const std::string message = ErrorOf("name = \"t\"\n[robot\nh = 0.57\n");
  EXPECT_EQ(message.rfind("t.toml:2: (syntax): ", 0), 0u) << message;
}

TEST(SpecRejects, UnreadableFile) {
  const std::string path = std::string(HOPSWEEP_SOURCE_DIR) + "/examples/no-such-spec.toml";
  try {
    LoadSpecFile(path, {});
    FAIL() << "loaded a missing file";
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": (file): cannot be read");
  }
}

TEST(SpecRejects, DirectoryIsAnUnreadableFile) {
  // A directory opens as a stream on Linux but cannot be read: it must not be parsed as an
  // empty spec (which would report a missing name instead).
  const std::string path = std::string(HOPSWEEP_SOURCE_DIR) + "/examples";
  try {
    LoadSpecFile(path, {});
    FAIL() << "loaded a directory";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key(), "(file)") << e.what();
  }
}

TEST(SpecRejects, LinspaceCountNotAWholeNumber) {
  const std::string message =
      ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { linspace = [5.0, 30.0, 2.5] }\n");
  EXPECT_NE(message.find("t.toml:4: robot.theta0"), std::string::npos) << message;
  EXPECT_NE(message.find("count must be a whole number >= 1"), std::string::npos) << message;
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { linspace = [5.0, 30.0, 0] }\n")
                .find("count must be a whole number >= 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name = \"t\"\n[robot]\nh = 0.57\ntheta0 = { linspace = [5.0, 30.0] }\n")
                .find("expected [first, last, count]"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Axis values.

TEST(AxisValues, StepsEndExactlyAtTo) {
  const std::vector<double> v = Steps(5.0, 30.0, 0.5, 1000);
  ASSERT_EQ(v.size(), 51u);
  EXPECT_EQ(v.front(), 5.0);
  EXPECT_EQ(v[1], 5.5);
  EXPECT_EQ(v.back(), 30.0);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i], 5.0 + 0.5 * static_cast<double>(i));
}

TEST(AxisValues, StepsWithTenthsKeepsTheLastValue) {
  // 0.3 / 0.1 = 2.9999999999999996 in floating point: the 1e-9 slack keeps 0.3.
  const std::vector<double> v = Steps(0.0, 0.3, 0.1, 1000);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v.back(), 0.3, kRoundOff);
  // A single value when from == to.
  EXPECT_EQ(Steps(7.0, 7.0, 1.0, 1000), std::vector<double>{7.0});
}

TEST(AxisValues, StepsRejectsBadRanges) {
  EXPECT_THROW(Steps(30.0, 5.0, 0.5, 1000), AxisError);
  EXPECT_THROW(Steps(5.0, 30.0, 0.0, 1000), AxisError);
  EXPECT_THROW(Steps(5.0, 30.0, -0.5, 1000), AxisError);
  EXPECT_THROW(Steps(5.0, 30.0, 0.5, 50), AxisError);  // 51 values > 50
  EXPECT_EQ(Steps(5.0, 30.0, 0.5, 51).size(), 51u);
}

TEST(AxisValues, LinspaceValues) {
  const std::vector<double> v = Linspace(0.0, 1.0, 5, false, 1000);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(Linspace(3.0, 9.0, 1, false, 1000), std::vector<double>{3.0});
  const std::vector<double> down = Linspace(1.0, -1.0, 3, false, 1000);
  EXPECT_EQ(down, (std::vector<double>{1.0, 0.0, -1.0}));
}

TEST(AxisValues, LinspaceEndsExactlyAtFirstAndLast) {
  // A grid written as a linspace must contain its end points exactly, as a list would, so a
  // point shares its content key with the same point written another way.
  for (const auto& [first, last] : {std::pair{0.3, 0.9}, std::pair{0.57, 0.7},
                                    std::pair{0.1, 0.7}, std::pair{5.0, 30.0}}) {
    const std::vector<double> v = Linspace(first, last, 4, false, 1000);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v.front(), first);
    EXPECT_EQ(v.back(), last) << "linspace [" << first << ", " << last << ", 4] ends at "
                              << std::hexfloat << v.back();
  }
}

TEST(AxisValues, LogspaceValues) {
  const std::vector<double> v = Linspace(0.0, 3.0, 4, true, 1000);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 10.0);
  EXPECT_DOUBLE_EQ(v[2], 100.0);
  EXPECT_DOUBLE_EQ(v[3], 1000.0);
  const std::vector<double> half = Linspace(-1.0, 0.0, 3, true, 1000);
  EXPECT_NEAR(half[1], std::pow(10.0, -0.5), kRoundOff);
}

TEST(AxisValues, LinspaceRejectsBadCounts) {
  EXPECT_THROW(Linspace(0.0, 1.0, 2.5, false, 1000), AxisError);
  EXPECT_THROW(Linspace(0.0, 1.0, 0.0, false, 1000), AxisError);
  EXPECT_THROW(Linspace(0.0, 1.0, -3.0, false, 1000), AxisError);
  EXPECT_THROW(Linspace(0.0, 1.0, 1001.0, false, 1000), AxisError);
}

TEST(AxisValues, SpecRangeFormsExpand) {
  const SweepSpec spec = Parse(
      "name = \"t\"\n[robot]\nh = { linspace = [0.6, 0.9, 4] }\nk = { logspace = [3.0, 4.0, 2] }\n"
      "theta0 = { from = 5.0, to = 30.0, step = 0.5 }\n");
  EXPECT_EQ(spec.total_points, 4u * 2u * 51u);
  EXPECT_EQ(PointAt(spec, 0).params.robot.stiffness_N_per_m, 1000.0);
  EXPECT_DOUBLE_EQ(PointAt(spec, 4 * 51).params.robot.stiffness_N_per_m, 10000.0);
  EXPECT_NEAR(PointAt(spec, 51).gait.apex_height_m, 0.7, kRoundOff);
  EXPECT_NEAR(PointAt(spec, 3 * 51).gait.apex_height_m, 0.9, kRoundOff);
}

// ---------------------------------------------------------------------------------------------
// The cut into jobs.

SweepSpec SpecWithLines(std::uint64_t lines, std::uint64_t theta0_count) {
  std::string text = "name = \"t\"\n[robot]\n";
  text += "h = { linspace = [0.6, 0.9, " + std::to_string(lines) + "] }\n";
  text += "theta0 = { linspace = [10.0, 40.0, " + std::to_string(theta0_count) + "] }\n";
  return Parse(text);
}

void ExpectJobsPartitionTheGrid(const SweepSpec& spec) {
  const std::uint64_t size = JobSize(spec);
  const std::uint64_t count = JobCount(spec);
  const std::uint64_t line = Theta0Count(spec);
  const std::uint64_t lines = spec.total_points / line;
  ASSERT_GT(size, 0u);
  EXPECT_EQ(size % line, 0u) << "job size " << size << " is not a whole number of " << line
                             << "-point lines";
  EXPECT_LE(size, std::max(kTargetJobPoints, line));
  EXPECT_GE(count, std::min<std::uint64_t>(kMinJobs, lines));
  std::uint64_t next = 0;
  for (std::uint64_t j = 0; j < count; ++j) {
    const JobRange r = JobAt(spec, j);
    ASSERT_EQ(r.begin, next) << "job " << j << " leaves a gap or overlaps";
    ASSERT_GT(r.end, r.begin) << "job " << j << " is empty";
    ASSERT_LE(r.end, spec.total_points);
    ASSERT_EQ(r.begin % line, 0u) << "job " << j << " starts inside a theta0 line";
    next = r.end;
  }
  EXPECT_EQ(next, spec.total_points);
}

TEST(JobPlan, ExamplesArePartitionedIntoWholeLines) {
  for (const char* name : {"paper-fig3.toml", "paper-table1.toml", "paper-fig6.toml"}) {
    SCOPED_TRACE(name);
    ExpectJobsPartitionTheGrid(LoadSpecFile(Example(name), {}));
  }
  // Fig. 3 has 4 lines: one job per line.
  const SweepSpec fig3 = LoadSpecFile(Example("paper-fig3.toml"), {});
  EXPECT_EQ(JobSize(fig3), 51u);
  EXPECT_EQ(JobCount(fig3), 4u);
}

TEST(JobPlan, ManyShapesArePartitionedIntoWholeLines) {
  for (std::uint64_t lines : {1u, 2u, 15u, 16u, 17u, 31u, 32u, 33u, 100u, 1000u}) {
    for (std::uint64_t theta0 : {1u, 7u, 51u, 600u}) {
      SCOPED_TRACE(std::to_string(lines) + " lines of " + std::to_string(theta0));
      ExpectJobsPartitionTheGrid(SpecWithLines(lines, theta0));
    }
  }
}

TEST(JobPlan, LargeSweepJobsAreNearTheTarget) {
  const SweepSpec spec = SpecWithLines(1000, 51);
  // 2048 / 51 = 40 lines per job.
  static_assert(kTargetJobPoints == 2048);
  EXPECT_EQ(JobSize(spec), 2040u);
  EXPECT_EQ(JobCount(spec), 25u);
  const JobRange last = JobAt(spec, JobCount(spec) - 1);
  EXPECT_EQ(last.end, spec.total_points);
}

TEST(JobPlan, LastJobIsClippedToTheGrid) {
  const SweepSpec spec = SpecWithLines(1001, 51);  // 1001 lines, 40 per job
  EXPECT_EQ(JobCount(spec), 26u);
  const JobRange last = JobAt(spec, 25);
  EXPECT_EQ(last.begin, 25u * 2040u);
  EXPECT_EQ(last.end, 1001u * 51u);
}

TEST(JobPlan, HundredMillionPointGridIsPartitioned) {
  const std::string text = R"(name = "huge"
[robot]
m = { linspace = [5.0, 50.0, 1000] }
k = { linspace = [1000.0, 50000.0, 1000] }
h = 0.57
theta0 = { linspace = [5.0, 30.0, 100] }
)";
  const SweepSpec spec = Parse(text);
  EXPECT_EQ(JobSize(spec), 2000u);  // 20 lines of 100
  EXPECT_EQ(JobCount(spec), 50'000u);
  ExpectJobsPartitionTheGrid(spec);
}

TEST(JobPlan, EstimatedSecondsCountsSamplesAndLines) {
  const SweepSpec fig3 = LoadSpecFile(Example("paper-fig3.toml"), {});
  // 204 warm samples at 150 us plus 4 line starts at another 150 us.
  EXPECT_NEAR(EstimatedSeconds(fig3), (204 + 4) * 150e-6, kRoundOff);
  EXPECT_LT(EstimatedSeconds(fig3), EstimatedSeconds(LoadSpecFile(Example("paper-table1.toml"), {})));
}

}  // namespace
}  // namespace hopsweep::spec

namespace hopsweep::spec {
namespace {

// Adaptive sweeps (theta0 = "optimize"): one point per cell, one cell per job.
constexpr const char* kAdaptive =
    "name = \"a\"\n[robot]\nh = [0.6, 0.7]\nm = [5.0, 10.0, 20.0]\ntheta0 = \"optimize\"\n";

TEST(AdaptiveSpec, HasOnePointPerCellAndOneCellPerJob) {
  const SweepSpec spec = Parse(kAdaptive);
  ASSERT_TRUE(spec.optimize.has_value());
  EXPECT_EQ(spec.total_points, 6u);  // 2 h x 3 m, no theta0 axis
  EXPECT_EQ(Theta0Count(spec), 1u);
  EXPECT_EQ(JobSize(spec), 1u);
  EXPECT_EQ(JobCount(spec), 6u);
  // Defaults: the range and tolerance documented in docs/sweep-spec.md.
  EXPECT_EQ(spec.optimize->from_deg, 5.0);
  EXPECT_EQ(spec.optimize->to_deg, 35.0);
  EXPECT_EQ(spec.optimize->tol_deg, 0.01);
}

TEST(AdaptiveSpec, OptimizeTableSetsRangeToleranceAndScan) {
  const SweepSpec spec = Parse(std::string(kAdaptive) +
                               "[optimize]\nfrom = 8.0\nto = 30.0\ntol = 0.05\nscan_step = 2.0\n");
  EXPECT_EQ(spec.optimize->from_deg, 8.0);
  EXPECT_EQ(spec.optimize->to_deg, 30.0);
  EXPECT_EQ(spec.optimize->tol_deg, 0.05);
  EXPECT_EQ(spec.optimize->scan_step_deg, 2.0);
}

TEST(AdaptiveSpec, BadOptimizeValuesNameTheKeyValueAndRange) {
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[optimize]\ntol = 0.0\n"),
            "t.toml:7: optimize.tol = 0: out of range: 1e-6 <= tol <= 1 deg");
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[optimize]\nfrom = 30.0\nto = 20.0\n"),
            "t.toml:8: optimize.to = 20: out of range: from < to < 80 deg");
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[optimize]\nsteps = 3\n"),
            "t.toml:7: optimize.steps = 3: unknown key (allowed: from, to, tol, scan_step, stable)");
}

TEST(AdaptiveSpec, StableAsksForTheStableSetAndNeedsTheEigenvalue) {
  EXPECT_FALSE(Parse(kAdaptive).optimize->stable);
  EXPECT_TRUE(Parse(std::string(kAdaptive) + "[optimize]\nstable = true\n").optimize->stable);
  EXPECT_FALSE(Parse(std::string(kAdaptive) + "[optimize]\nstable = false\n").optimize->stable);
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[optimize]\nstable = 1\n"),
            "t.toml:7: optimize.stable = 1: expected true or false");
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[optimize]\nstable = true\n[solver]\nstability = false\n"),
            "t.toml:7: optimize.stable = true: needs the eigenvalue of every sample: [solver] stability = true (the "
            "default)");
  EXPECT_EQ(ErrorOf(std::string(kAdaptive) + "[solver]\nstability = 1\n"),
            "t.toml:7: solver.stability = 1: expected true or false");
}

TEST(AdaptiveSpec, OtherStringsAndAnOrphanOptimizeTableAreRejected) {
  EXPECT_EQ(ErrorOf("name = \"a\"\n[robot]\nh = 0.6\ntheta0 = \"best\"\n"),
            "t.toml:4: robot.theta0 = \"best\": expected angles in deg, or \"optimize\" for an adaptive search");
  EXPECT_EQ(ErrorOf("name = \"a\"\n[robot]\nh = 0.6\ntheta0 = 10.0\n[optimize]\ntol = 0.1\n"),
            "t.toml:5: optimize = {...}: given, but robot.theta0 is not \"optimize\"");
}

// One byte cap for everyone (kMaxSpecBytes): a spec the coordinator takes is never one its
// workers refuse. A valid spec padded with a comment to one byte over is refused, naming the
// size and the cap; the same spec at the cap parses.
TEST(SpecLimitsTest, ASpecOverTheSharedByteCapIsRefusedBeforeParsing) {
  const std::string head = "name = \"padded\"\n[robot]\nh = 0.57\ntheta0 = 15.0\n#";
  std::string at_cap = head + std::string(kMaxSpecBytes - head.size() - 1, 'x') + "\n";
  ASSERT_EQ(at_cap.size(), kMaxSpecBytes);
  EXPECT_EQ(ParseSpec(at_cap, "at-cap.toml", {}).total_points, 1u);
  const std::string over = at_cap + "\n";
  try {
    ParseSpec(over, "over.toml", {});
    FAIL() << "a spec over the cap was parsed";
  } catch (const SpecError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(kMaxSpecBytes + 1) + " bytes"), std::string::npos) << what;
    EXPECT_NE(what.find("larger than the " + std::to_string(kMaxSpecBytes)), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hopsweep::spec
