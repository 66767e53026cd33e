#include "core/design/design_spec.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/spec/spec_error.h"

namespace hopsweep::design {
namespace {

std::string Example(const std::string& name) { return std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + name; }

// A valid design over g_e, with `extra` appended to its [design] table's end (TOML lets a later
// table follow), and `replace` substituted for the variable block when given.
std::string Spec(const std::string& variables = "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 2000.0\nlog = true\n",
                 const std::string& extra = "", const std::string& optimize = "[optimize]\nfrom = 5.0\nto = 35.0\n",
                 const std::string& motor = "[motor]\nkm = 0.04\nge = 50.0\nr = 4.0\nvmax = 48.0\n") {
  return "name = \"d\"\nmodel = \"slip\"\n[robot]\nh = 0.57\ntheta0 = \"optimize\"\n" + optimize + motor +
         "[design]\nobjective = \"ehat_opt\"\nscan = 5\nmax_evaluations = 40\n" + variables + extra;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseDesignSpec(text, "d.toml");
  } catch (const spec::SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(DesignSpec, ParsesTheExamples) {
  const DesignSpec a = LoadDesignFile(Example("redesign-fig3.toml"));
  ASSERT_EQ(a.variables.size(), 1u);
  EXPECT_EQ(a.variables[0].name, "ge");
  EXPECT_EQ(a.variables[0].from, 10.0);
  EXPECT_EQ(a.variables[0].to, 2000.0);
  EXPECT_TRUE(a.variables[0].log);
  EXPECT_EQ(a.objective, Objective::kEhatOpt);
  EXPECT_TRUE(a.constraints.motor_feasible);
  EXPECT_FALSE(a.constraints.self_stable);
  const DesignSpec b = LoadDesignFile(Example("redesign-fig3-stable.toml"));
  EXPECT_EQ(b.objective, Objective::kEhatOptStable);
  EXPECT_TRUE(b.constraints.self_stable);
  EXPECT_TRUE(b.base.optimize->stable);
}

TEST(DesignSpec, DesignPointSetsTheVariable) {
  const DesignSpec d = ParseDesignSpec(Spec(), "d.toml");
  const spec::Point p = DesignPoint(d, 0, {123.0});
  EXPECT_EQ(p.params.motor.transmission_rad_per_m, 123.0);
  EXPECT_EQ(p.gait.apex_height_m, 0.57);
}

TEST(DesignSpec, RefusesEmptyBounds) {
  const std::string e = ErrorOf(Spec("[[design.variables]]\nname = \"ge\"\nfrom = 100.0\nto = 100.0\n"));
  EXPECT_NE(e.find("d.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("design.variables[0].to = 100: empty bounds: needs from < to (from = 100)"), std::string::npos) << e;
}

TEST(DesignSpec, RefusesAVariableThatIsNotAParameter) {
  std::string e = ErrorOf(Spec("[[design.variables]]\nname = \"spring\"\nfrom = 1.0\nto = 2.0\n"));
  EXPECT_NE(e.find("design.variables[0].name = \"spring\": not a robot or motor parameter (allowed: m, k, L, Ib, Il, b, g, km, ge, r, vmax)"),
            std::string::npos) << e;
  // theta0 is each evaluation's own optimum, not a design variable.
  e = ErrorOf(Spec("[[design.variables]]\nname = \"theta0_deg\"\nfrom = 1.0\nto = 2.0\n"));
  EXPECT_NE(e.find("not a robot or motor parameter"), std::string::npos) << e;
}

TEST(DesignSpec, RefusesBoundsOutsideTheModel) {
  const std::string e = ErrorOf(Spec("[[design.variables]]\nname = \"k\"\nfrom = -5.0\nto = 2000.0\n"));
  EXPECT_NE(e.find("design.variables[0].from = -5: outside the model's range"), std::string::npos) << e;
  const std::string log = ErrorOf(Spec("[[design.variables]]\nname = \"b\"\nfrom = 0.0\nto = 5.0\nlog = true\n"));
  EXPECT_NE(log.find("design.variables[0].from = 0: a log-scaled variable needs from > 0"), std::string::npos) << log;
}

TEST(DesignSpec, RefusesInfeasibleConstraintSets) {
  // Stable objective without the stable-set search.
  std::string e = ErrorOf(Spec().replace(Spec().find("\"ehat_opt\""), 10, "\"ehat_opt_stable\""));
  EXPECT_NE(e.find("design.objective = \"ehat_opt_stable\": ehat_opt_stable needs the self-stable set"),
            std::string::npos) << e;
  // A motor constraint on a motor without a voltage limit.
  e = ErrorOf(Spec(Spec().substr(0, 0) + "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 2000.0\n",
                   "[design.constraints]\nmotor_feasible = true\n", "[optimize]\nfrom = 5.0\nto = 35.0\n",
                   "[motor]\nkm = 0.04\nr = 4.0\n"));
  EXPECT_NE(e.find("design.constraints.motor_feasible = true: the motor has no voltage limit to hold"),
            std::string::npos) << e;
  // A speed no hopper reaches.
  e = ErrorOf(Spec(Spec().substr(0, 0) + "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 2000.0\n",
                   "[design.constraints]\nmin_speed = 500.0\n"));
  EXPECT_NE(e.find("design.constraints.min_speed = 500: out of range: 0 to 50 m/s"), std::string::npos) << e;
  // The stable objective with the stability constraint turned off contradicts itself.
  const std::string stable = Spec("[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 2000.0\n",
                                  "[design.constraints]\nself_stable = false\n",
                                  "[optimize]\nfrom = 5.0\nto = 35.0\nstable = true\n");
  e = ErrorOf(stable.substr(0, stable.find("\"ehat_opt\"")) + "\"ehat_opt_stable\"" +
              stable.substr(stable.find("\"ehat_opt\"") + 10));
  EXPECT_NE(e.find("design.constraints.self_stable = false: contradicts objective"), std::string::npos) << e;
}

TEST(DesignSpec, RefusesOtherMistakes) {
  EXPECT_NE(ErrorOf(Spec("")).find("design.variables: expected [[design.variables]] tables"), std::string::npos);
  EXPECT_NE(ErrorOf(Spec(Spec().substr(0, 0) + "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 20.0\n"
                         "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 20.0\n"))
                .find("design.variables[1].name = \"ge\": named twice"),
            std::string::npos);
  // A grid spec (no theta0 = "optimize") has no per-cell optimum to evaluate.
  std::string grid = Spec();
  grid.replace(grid.find("theta0 = \"optimize\""), 19, "theta0 = 15.0");
  grid.replace(grid.find("[optimize]\nfrom = 5.0\nto = 35.0\n"), 31, "");
  EXPECT_NE(ErrorOf(grid).find("robot.theta0: a design's every evaluation is a per-cell optimum"), std::string::npos)
      << ErrorOf(grid);
  // A design variable on an axis of the base spec.
  std::string axis = Spec("[[design.variables]]\nname = \"k\"\nfrom = 5000.0\nto = 20000.0\n");
  axis.replace(axis.find("h = 0.57"), 8, "h = 0.57\nk = [5000.0, 10000.0]");
  EXPECT_NE(ErrorOf(axis).find("design.variables[0].name = \"k\": varies along the base spec's axis robot.k"),
            std::string::npos) << ErrorOf(axis);
  EXPECT_NE(ErrorOf(Spec(Spec().substr(0, 0) + "[[design.variables]]\nname = \"ge\"\nfrom = 10.0\nto = 20.0\n",
                         "[design.constraints]\nfast = true\n"))
                .find("design.constraints.fast = true: unknown key"),
            std::string::npos);
}

TEST(DesignSpec, ASweepRefusesADesignSpec) {
  try {
    spec::ParseSpec(Spec(), "d.toml", {});
    ADD_FAILURE() << "a plain sweep accepted a [design] table";
  } catch (const spec::SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("design = {...}: a design spec: run it with `hopsweep design SPEC`"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hopsweep::design
