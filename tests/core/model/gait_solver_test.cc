#include "core/model/gait_solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/test_tolerances.h"
#include "core/model/flight.h"
#include "core/model/workspace.h"

namespace hopsweep::model {
namespace {

using testing::kDeg;

HopperParams Params(ModelKind kind, GaitMethod method = GaitMethod::kNewton,
                    IntegratorKind integrator = IntegratorKind::kCvodeAdams) {
  HopperParams params;
  params.model.kind = kind;
  params.solver.method = method;
  params.solver.integrator = integrator;
  params.solver.rtol = testing::kTestRtol;
  return params;
}

class PassiveGait : public ::testing::TestWithParam<ModelKind> {
 protected:
  Workspace workspace_;
};

// The defining property: integrate the whole stance at the solved x_dot0 and check that the
// robot lifts off at +theta0 and flies back up to the same apex.
TEST_P(PassiveGait, IsPeriodic) {
  const HopperParams params = Params(GetParam());
  for (const GaitParams gait : {GaitParams{0.57, 15 * kDeg}, GaitParams{0.70, 25 * kDeg},
                                GaitParams{0.52, 8 * kDeg}}) {
    StanceIntegrator& integrator = workspace_.Integrator(params.solver.integrator);
    const GaitSolution solution = SolvePassiveGait(params, gait, integrator);
    ASSERT_EQ(solution.status, GaitStatus::kOk) << solution.message;
    EXPECT_LE(std::abs(solution.residual_rad), params.solver.gait_tol_rad);

    const StanceTrace full =
        integrator.Integrate(MakeStanceConstants(params), solution.start, StanceStop::kLiftoff,
                             StanceVariations::kNone, params.solver.rtol);
    ASSERT_EQ(full.outcome, StanceOutcome::kReachedStop);
    const StanceState& lo = full.liftoff;
    EXPECT_NEAR(lo[kAngle], gait.touchdown_angle_rad, testing::kPeriodicityBound);
    const CartesianVelocity v = ToCartesian(lo[kLength], lo[kAngle], lo[kLengthRate],
                                            lo[kAngleRate]);
    const double next_apex = lo[kLength] * std::cos(lo[kAngle]) +
                             v.y_dot_m_per_s * v.y_dot_m_per_s / (2 * params.robot.gravity_m_per_s2);
    EXPECT_NEAR(next_apex, gait.apex_height_m, testing::kPeriodicityBound * params.robot.leg_length_m);
    EXPECT_NEAR(v.x_dot_m_per_s, solution.apex_speed_m_per_s,
                testing::kPeriodicityBound * solution.apex_speed_m_per_s);
    // Symmetric stance: liftoff at twice the mid-stance time.
    EXPECT_NEAR(full.liftoff_time_s, 2 * solution.half_stance.mid_time_s,
                testing::kPeriodicityBound * full.liftoff_time_s);
  }
}

TEST_P(PassiveGait, NewtonAndBracketingFindTheSameRoot) {
  const GaitParams gait{0.57, 15 * kDeg};
  const GaitSolution newton = SolvePassiveGait(
      Params(GetParam(), GaitMethod::kNewton), gait,
      workspace_.Integrator(IntegratorKind::kCvodeAdams));
  const GaitSolution bracketing = SolvePassiveGait(
      Params(GetParam(), GaitMethod::kBracketing), gait,
      workspace_.Integrator(IntegratorKind::kCvodeAdams));
  ASSERT_EQ(newton.status, GaitStatus::kOk);
  ASSERT_EQ(bracketing.status, GaitStatus::kOk);
  // Both stop at |theta(t_mid)| <= 1e-12 rad; d theta_mid / d x_dot0 ~ 0.1 s/m here, so the
  // roots agree to ~1e-11 m/s plus the integration noise of ~rtol: 1e-9 relative is safe.
  EXPECT_NEAR(newton.apex_speed_m_per_s, bracketing.apex_speed_m_per_s,
              1e-9 * newton.apex_speed_m_per_s);
  EXPECT_LT(newton.integrations, bracketing.integrations);
}

TEST_P(PassiveGait, CvodeAndArkodeAgree) {
  const GaitParams gait{0.70, 20 * kDeg};
  const HopperParams cvode = Params(GetParam(), GaitMethod::kNewton, IntegratorKind::kCvodeAdams);
  const HopperParams arkode = Params(GetParam(), GaitMethod::kNewton, IntegratorKind::kArkodeErk);
  const GaitSolution a = SolvePassiveGait(cvode, gait, workspace_.Integrator(IntegratorKind::kCvodeAdams));
  const GaitSolution b = SolvePassiveGait(arkode, gait, workspace_.Integrator(IntegratorKind::kArkodeErk));
  ASSERT_EQ(a.status, GaitStatus::kOk);
  ASSERT_EQ(b.status, GaitStatus::kOk);
  EXPECT_NEAR(a.apex_speed_m_per_s, b.apex_speed_m_per_s,
              testing::kCrossIntegratorBound * a.apex_speed_m_per_s);
  EXPECT_NEAR(a.half_stance.mid[kWork], b.half_stance.mid[kWork],
              testing::kCrossIntegratorBound * a.half_stance.mid[kWork]);
}

TEST_P(PassiveGait, WarmStartNeedsFewerIntegrations) {
  const HopperParams params = Params(GetParam());
  StanceIntegrator& integrator = workspace_.Integrator(params.solver.integrator);
  const GaitSolution cold = SolvePassiveGait(params, GaitParams{0.57, 15 * kDeg}, integrator);
  const GaitSolution previous = SolvePassiveGait(params, GaitParams{0.57, 14.5 * kDeg}, integrator);
  ASSERT_EQ(cold.status, GaitStatus::kOk);
  const GaitSolution warm = SolvePassiveGait(params, GaitParams{0.57, 15 * kDeg}, integrator,
                                             previous.apex_speed_m_per_s);
  ASSERT_EQ(warm.status, GaitStatus::kOk);
  EXPECT_LT(warm.integrations, cold.integrations);
  EXPECT_LE(warm.integrations, 3);
}

INSTANTIATE_TEST_SUITE_P(Models, PassiveGait, ::testing::Values(ModelKind::kSlip, ModelKind::kFull),
                         [](const auto& info) { return std::string(Name(info.param)); });

TEST(PassiveGaitStatus, FallingStanceIsAStatusNotAnError) {
  HopperParams params = Params(ModelKind::kSlip);
  params.robot.stiffness_N_per_m = 500.0;  // too soft to carry 10 kg through a 45 deg stance
  Workspace workspace;
  const GaitSolution s = SolvePassiveGait(params, GaitParams{0.6, 45 * kDeg},
                                          workspace.Integrator(params.solver.integrator));
  EXPECT_EQ(s.status, GaitStatus::kFalls);
  EXPECT_FALSE(s.message.empty());
  EXPECT_GT(std::abs(s.residual_rad), 1e-3);  // the search closed on a jump, not a root
}

// Scripted integrators exercise the solver's decisions on outcomes that are hard to provoke
// with real physics. They stand in for the integrator only in these unit tests of the solver.
class ScriptedIntegrator : public StanceIntegrator {
 public:
  explicit ScriptedIntegrator(StanceOutcome outcome) : outcome_(outcome) {}
  StanceTrace Integrate(const StanceConstants&, const StanceStart&, StanceStop, StanceVariations,
                        double) override {
    ++calls;
    StanceTrace trace;
    trace.outcome = outcome_;
    trace.error_flag = -4;
    return trace;
  }
  StanceTrace IntegrateFor(const StanceConstants& c, const StanceStart& start, double,
                           StanceVariations variations, double rtol) override {
    return Integrate(c, start, StanceStop::kMidStance, variations, rtol);
  }
  void IntegrateEnsembleFor(const StanceConstants& c, std::span<const StanceStart> starts,
                            std::span<const double>, double rtol,
                            std::span<StanceTrace> traces) override {
    for (std::size_t i = 0; i < traces.size() && i < starts.size(); ++i) {
      traces[i] = Integrate(c, starts[i], StanceStop::kMidStance, StanceVariations::kTangent, rtol);
    }
  }
  int calls = 0;

 private:
  StanceOutcome outcome_;
};

TEST(PassiveGaitStatus, NoStanceReachingMidStanceIsNoPeriodicGait) {
  ScriptedIntegrator always_collapses(StanceOutcome::kCollapsed);
  const GaitSolution s =
      SolvePassiveGait(Params(ModelKind::kSlip), GaitParams{0.57, 15 * kDeg}, always_collapses);
  EXPECT_EQ(s.status, GaitStatus::kNoPeriodicGait);
  EXPECT_NE(s.message.find("collapses"), std::string::npos);
  EXPECT_GT(always_collapses.calls, 10);  // it searched before giving up
}

TEST(PassiveGaitStatus, IntegratorErrorIsReported) {
  ScriptedIntegrator broken(StanceOutcome::kIntegratorError);
  const GaitSolution s =
      SolvePassiveGait(Params(ModelKind::kSlip), GaitParams{0.57, 15 * kDeg}, broken);
  EXPECT_EQ(s.status, GaitStatus::kIntegratorFailed);
  EXPECT_NE(s.message.find("-4"), std::string::npos);
}

}  // namespace
}  // namespace hopsweep::model
