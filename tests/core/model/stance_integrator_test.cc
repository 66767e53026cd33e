#include "core/model/stance_integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/test_tolerances.h"
#include "core/model/flight.h"

namespace hopsweep::model {
namespace {

using testing::kDeg;

struct Case {
  ModelKind model;
  IntegratorKind integrator;
};

class StanceIntegratorTest : public ::testing::TestWithParam<Case> {
 protected:
  HopperParams Params() const {
    HopperParams params;
    params.model.kind = GetParam().model;
    params.solver.rtol = testing::kTestRtol;
    return params;
  }
  SundialsContext context_;
};

// An arbitrary (not symmetric) touchdown: conservation holds along any stance.
StanceStart SomeTouchdown(const HopperParams& params) {
  return MakeStanceStart(params.robot, GaitParams{0.6, 18 * kDeg}, 3.1);
}

TEST_P(StanceIntegratorTest, LosslessStanceConservesMechanicalEnergy) {
  const HopperParams params = Params();
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(params);
  const StanceStart start = SomeTouchdown(params);
  const StanceTrace trace =
      integrator->Integrate(c, start, StanceStop::kLiftoff, StanceVariations::kNone,
                            params.solver.rtol);
  ASSERT_EQ(trace.outcome, StanceOutcome::kReachedStop);

  StanceState touchdown{};
  touchdown[kLength] = c.leg_length_m;
  touchdown[kAngle] = start.angle_rad;
  touchdown[kLengthRate] = start.length_rate_m_per_s;
  touchdown[kAngleRate] = start.angle_rate_rad_per_s;
  const double e0 = EnergyPerMass(c, touchdown.data());
  EXPECT_NEAR(EnergyPerMass(c, trace.mid.data()), e0, testing::kEnergyDriftBound * std::abs(e0));
  EXPECT_NEAR(EnergyPerMass(c, trace.liftoff.data()), e0,
              testing::kEnergyDriftBound * std::abs(e0));
}

TEST_P(StanceIntegratorTest, EventsLandOnTheirGuards) {
  const HopperParams params = Params();
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(params);
  const StanceTrace trace = integrator->Integrate(c, SomeTouchdown(params), StanceStop::kLiftoff,
                                                  StanceVariations::kNone, params.solver.rtol);
  ASSERT_EQ(trace.outcome, StanceOutcome::kReachedStop);
  // The root finder places an event to ~rtol in time; the guard's rate there is O(1-10) in SI,
  // so the guard function is zero to ~1e-9.
  EXPECT_NEAR(trace.mid[kLengthRate], 0.0, 1e-8);
  EXPECT_NEAR(trace.liftoff[kLength], c.leg_length_m, 1e-9);
  EXPECT_GT(trace.liftoff[kLengthRate], 0.0);
  EXPECT_GT(trace.liftoff_time_s, trace.mid_time_s);
  EXPECT_GT(trace.steps, 10);
}

TEST_P(StanceIntegratorTest, ReinitialisedIntegrationsRepeatExactly) {
  const HopperParams params = Params();
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(params);
  const StanceTrace first = integrator->Integrate(c, SomeTouchdown(params), StanceStop::kMidStance,
                                                  StanceVariations::kApexSpeed, params.solver.rtol);
  // A different integration in between must leave no trace in the next one.
  integrator->Integrate(c, MakeStanceStart(params.robot, GaitParams{0.8, 30 * kDeg}, 4.0),
                        StanceStop::kLiftoff, StanceVariations::kApexSpeed, 1e-6);
  const StanceTrace again = integrator->Integrate(c, SomeTouchdown(params), StanceStop::kMidStance,
                                                  StanceVariations::kApexSpeed, params.solver.rtol);
  EXPECT_EQ(first.mid, again.mid);
  EXPECT_EQ(first.steps, again.steps);
}

// IntegrateFor runs to the time it is given with no events: to the mid-stance time Integrate
// found it lands on Integrate's mid-stance state, and a time past it goes on through it.
TEST_P(StanceIntegratorTest, IntegrateForStopsAtItsTimeAndOnlyThere) {
  const HopperParams params = Params();
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(params);
  const StanceStart start = SomeTouchdown(params);
  const StanceTrace events = integrator->Integrate(c, start, StanceStop::kLiftoff,
                                                   StanceVariations::kTangent, params.solver.rtol);
  ASSERT_EQ(events.outcome, StanceOutcome::kReachedStop);
  const StanceTrace at_mid = integrator->IntegrateFor(c, start, events.mid_time_s,
                                                      StanceVariations::kTangent,
                                                      params.solver.rtol);
  ASSERT_EQ(at_mid.outcome, StanceOutcome::kReachedStop);
  EXPECT_EQ(at_mid.mid_time_s, events.mid_time_s);
  // Two integrations of one stance at rtol, each with ~100 steps of local error ~rtol, the first
  // also interpolated to its root: 1e3 rtol bounds their difference, states and tangents alike.
  for (std::size_t i = 0; i < kStanceStateWithTangentSize; ++i) {
    EXPECT_NEAR(at_mid.mid[i], events.mid[i],
                testing::kEnergyDriftBound * std::max(1.0, std::abs(events.mid[i])))
        << "entry " << i;
  }
  const StanceTrace past = integrator->IntegrateFor(c, start, events.liftoff_time_s,
                                                    StanceVariations::kTangent,
                                                    params.solver.rtol);
  ASSERT_EQ(past.outcome, StanceOutcome::kReachedStop);
  EXPECT_NEAR(past.mid[kLength], c.leg_length_m, 1e-8);  // at liftoff, as Integrate found it
  EXPECT_GT(past.mid[kLengthRate], 0.0);
}

// Members of an ensemble, each in its own scaled time, end where each would alone: three
// stances of different lengths (and the padding of the five places left) in one system.
TEST_P(StanceIntegratorTest, EnsembleMembersEndWhereEachWouldAlone) {
  const HopperParams params = Params();
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(params);
  const StanceStart starts[] = {SomeTouchdown(params),
                                MakeStanceStart(params.robot, GaitParams{0.8, 30 * kDeg}, 4.0),
                                MakeStanceStart(params.robot, GaitParams{0.5, 8 * kDeg}, 1.2)};
  double durations[3];
  StanceTrace alone[3];
  for (int m = 0; m < 3; ++m) {
    const StanceTrace events = integrator->Integrate(c, starts[m], StanceStop::kMidStance,
                                                     StanceVariations::kNone, params.solver.rtol);
    ASSERT_EQ(events.outcome, StanceOutcome::kReachedStop);
    durations[m] = events.mid_time_s;
    alone[m] = integrator->IntegrateFor(c, starts[m], durations[m], StanceVariations::kTangent,
                                        params.solver.rtol);
  }
  ASSERT_NE(durations[1], durations[2]);
  StanceTrace together[3];
  integrator->IntegrateEnsembleFor(c, starts, durations, params.solver.rtol, together);
  for (int m = 0; m < 3; ++m) {
    ASSERT_EQ(together[m].outcome, StanceOutcome::kReachedStop) << m;
    EXPECT_EQ(together[m].mid_time_s, durations[m]);
    // Each member passes its own error test at every shared step (the largest member norm):
    // the same 1e3 rtol bound as two integrations of one stance.
    for (std::size_t i = 0; i < kStanceStateWithTangentSize; ++i) {
      EXPECT_NEAR(together[m].mid[i], alone[m].mid[i],
                  testing::kEnergyDriftBound * std::max(1.0, std::abs(alone[m].mid[i])))
          << "member " << m << " entry " << i;
    }
    EXPECT_NEAR(together[m].mid[kLengthRate], 0.0, 1e-7);  // at its own mid-stance
  }
}

TEST_P(StanceIntegratorTest, ReportsFallsInsteadOfFailing) {
  HopperParams soft = Params();
  soft.robot.stiffness_N_per_m = 50.0;  // cannot stop a 5 m drop before the leg collapses
  auto integrator = MakeStanceIntegrator(GetParam().integrator, context_);
  const StanceConstants c = MakeStanceConstants(soft);
  const GaitParams drop{5.0, 5 * kDeg};
  auto outcome = [&](double x_dot0) {
    return integrator
        ->Integrate(c, MakeStanceStart(soft.robot, drop, x_dot0), StanceStop::kMidStance,
                    StanceVariations::kNone, soft.solver.rtol)
        .outcome;
  };
  // The CM's speed about the foot at touchdown is x_dot cos(5 deg) + y_dot sin(5 deg) with
  // y_dot = -9.9 m/s: it swings backwards for small x_dot0. Around 0.87 m/s it drops straight
  // down and the leg collapses; far above, the stance turns over the foot before l_dot = 0
  // or reaches mid-stance thanks to the centrifugal term.
  const StanceOutcome slow = outcome(0.05);
  EXPECT_TRUE(slow == StanceOutcome::kFellBackward || slow == StanceOutcome::kCollapsed);
  EXPECT_EQ(outcome(1.0), StanceOutcome::kCollapsed);
  EXPECT_EQ(outcome(40.0), StanceOutcome::kReachedStop);
  int falls = 0;
  for (double x_dot0 = 0.05; x_dot0 < 40.0; x_dot0 *= 1.2) {
    const StanceOutcome o = outcome(x_dot0);
    EXPECT_NE(o, StanceOutcome::kIntegratorError) << x_dot0;
    EXPECT_NE(o, StanceOutcome::kTimedOut) << x_dot0;
    falls += o == StanceOutcome::kFellBackward || o == StanceOutcome::kFellForward;
  }
  EXPECT_GT(falls, 0);
}

INSTANTIATE_TEST_SUITE_P(
    ModelsAndIntegrators, StanceIntegratorTest,
    ::testing::Values(Case{ModelKind::kSlip, IntegratorKind::kCvodeAdams},
                      Case{ModelKind::kFull, IntegratorKind::kCvodeAdams},
                      Case{ModelKind::kSlip, IntegratorKind::kArkodeErk},
                      Case{ModelKind::kFull, IntegratorKind::kArkodeErk}),
    [](const auto& info) {
      return std::string(Name(info.param.model)) + "_" + std::string(Name(info.param.integrator));
    });

}  // namespace
}  // namespace hopsweep::model
