#include "core/model/apex_stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/model/gait_solver.h"
#include "core/model/sample.h"
#include "tests/test_tolerances.h"

// The apex return map's eigenvalue against what is known about it without the production
// method: the unit eigenvalue and its eigenvectors, two independent computations of J, a
// limit with its own answer, dimensional analysis, and convergence (docs/validation.md §8).

namespace hopsweep::model {
namespace {

using testing::kDeg;

HopperParams Params(ModelKind kind) {
  HopperParams params;
  params.model.kind = kind;
  params.solver.rtol = testing::kTestRtol;
  return params;
}

struct Case {
  double h;
  double theta0_deg;
};
// Gaits across the range, none near lambda = 1 (where the two eigenvalues meet).
constexpr Case kCases[] = {{0.57, 8}, {0.57, 25}, {0.57, 45}, {0.70, 14}, {0.70, 33}, {0.70, 55}};

class ApexStabilityTest : public ::testing::TestWithParam<ModelKind> {
 protected:
  Sample At(const HopperParams& params, double h, double theta0_deg) {
    const Sample s = ComputeSample(params, GaitParams{h, theta0_deg * kDeg}, workspace_);
    EXPECT_EQ(s.status, SampleStatus::kOk) << s.message;
    EXPECT_EQ(s.stability, StabilityStatus::kOk) << h << " " << theta0_deg;
    return s;
  }
  StanceIntegrator& Integrator(const HopperParams& params) {
    return workspace_.Integrator(params.solver.integrator);
  }
  Workspace workspace_;
};

// A one-parameter family of fixed points (one passive gait per h) gives J an eigenvalue 1.
TEST_P(ApexStabilityTest, TheFamilyOfGaitsGivesTheEigenvalueOne) {
  const HopperParams params = Params(GetParam());
  for (const Case c : kCases) {
    const Sample s = At(params, c.h, c.theta0_deg);
    const double tr = Trace(s.apex_jacobian);
    const double det = Determinant(s.apex_jacobian);
    const double disc = tr * tr - 4.0 * det;
    ASSERT_GE(disc, 0.0);
    const double near_one =
        std::abs((tr + std::sqrt(disc)) / 2 - 1) < std::abs((tr - std::sqrt(disc)) / 2 - 1)
            ? (tr + std::sqrt(disc)) / 2
            : (tr - std::sqrt(disc)) / 2;
    EXPECT_NEAR(near_one, 1.0, testing::kEigenvalueBound) << c.h << " " << c.theta0_deg;
    EXPECT_NEAR(det, s.apex_eigenvalue, testing::kEigenvalueBound);  // det J = 1 * lambda
  }
}

// Its eigenvector is the family's tangent (1, d x_dot0 / dh), taken here from the gait solver by
// central differences with Richardson's correction: x_dot0 varies on the scale of the drop
// h - L cos theta0 ~ 0.07 m, so steps of 2 and 1 mm leave (1e-3 / 0.07)^4 ~ 4e-8, and the
// solves' noise (~1e-9 m/s) over 1 mm adds ~1e-6.
TEST_P(ApexStabilityTest, TheUnitEigenvectorIsTheFamilyOfGaits) {
  const HopperParams params = Params(GetParam());
  constexpr double kStep = 1e-3;  // m
  constexpr double kTangentBound = 1e-5;
  for (const Case c : kCases) {
    const Sample s = At(params, c.h, c.theta0_deg);
    auto central = [&](double step) {
      return (At(params, c.h + step, c.theta0_deg).apex_speed_m_per_s -
              At(params, c.h - step, c.theta0_deg).apex_speed_m_per_s) /
             (2 * step);
    };
    const double slope = (4 * central(kStep) - central(2 * kStep)) / 3;  // 1/s
    const ApexJacobian& j = s.apex_jacobian;
    EXPECT_NEAR(j.dh_dh + j.dh_dxdot * slope, 1.0,
                kTangentBound * (1 + std::abs(j.dh_dxdot * slope)))
        << c.h << " " << c.theta0_deg;
    EXPECT_NEAR(j.dxdot_dh + j.dxdot_dxdot * slope, slope,
                kTangentBound * (std::abs(j.dxdot_dh) + std::abs(j.dxdot_dxdot * slope)))
        << c.h << " " << c.theta0_deg;
  }
}

// The SLIP conserves g h + x_dot^2 / 2 from apex to apex, so (g, x_dot) J = (g, x_dot).
TEST(ApexStabilitySlip, EnergyIsTheLeftEigenvector) {
  const HopperParams params = Params(ModelKind::kSlip);
  Workspace workspace;
  for (const Case c : kCases) {
    const Sample s = ComputeSample(params, GaitParams{c.h, c.theta0_deg * kDeg}, workspace);
    ASSERT_EQ(s.stability, StabilityStatus::kOk);
    const double g = params.robot.gravity_m_per_s2;
    const double v = s.apex_speed_m_per_s;
    const ApexJacobian& j = s.apex_jacobian;
    EXPECT_NEAR(g * j.dh_dh + v * j.dxdot_dh, g,
                testing::kEigenvalueBound * (std::abs(g * j.dh_dh) + std::abs(v * j.dxdot_dh)));
    EXPECT_NEAR(
        g * j.dh_dxdot + v * j.dxdot_dxdot, v,
        testing::kEigenvalueBound * (std::abs(g * j.dh_dxdot) + std::abs(v * j.dxdot_dxdot)));
    // lambda = dh'/dh at constant energy: J applied to the level's tangent (x_dot, -g).
    const double tangent_h = j.dh_dh * v - j.dh_dxdot * g;
    EXPECT_NEAR(tangent_h / v, s.apex_eigenvalue, testing::kEigenvalueBound);
  }
}

// The whole stance integrated with its transition matrix, no symmetry assumed, at the test rtol.
TEST_P(ApexStabilityTest, AgreesWithTheWholeStanceWithoutSymmetry) {
  const HopperParams params = Params(GetParam());
  for (const Case c : kCases) {
    const Sample s = At(params, c.h, c.theta0_deg);
    const std::optional<ApexJacobian> whole = WholeStanceApexJacobian(
        params, GaitParams{c.h, c.theta0_deg * kDeg}, s.apex_speed_m_per_s, Integrator(params));
    ASSERT_TRUE(whole);
    EXPECT_NEAR(Trace(*whole) - 1.0, s.apex_eigenvalue, testing::kEigenvalueBound);
    EXPECT_NEAR(whole->dh_dxdot, s.apex_jacobian.dh_dxdot,
                testing::kEigenvalueBound * std::abs(whole->dh_dxdot));
    EXPECT_NEAR(whole->dxdot_dh, s.apex_jacobian.dxdot_dh,
                testing::kEigenvalueBound * std::abs(whole->dxdot_dh));
  }
}

// Central differences of the integrated nonlinear map at rtol 1e-12: truncation ~ (step/0.1)^2
// ~ 1e-6 relative for steps of 1e-4 (h - L and x_dot0 set the scale), noise ~ 1e-12 / 1e-4.
TEST_P(ApexStabilityTest, AgreesWithFiniteDifferencesOfTheIntegratedMap) {
  const HopperParams params = Params(GetParam());
  HopperParams fine = params;
  fine.solver.rtol = 1e-12;
  constexpr double kStep = 1e-4;
  constexpr double kFiniteDifferenceBound = 1e-5;
  for (const Case c : kCases) {
    const Sample s = At(params, c.h, c.theta0_deg);
    const std::optional<ApexJacobian> fd =
        FiniteDifferenceApexJacobian(fine, GaitParams{c.h, c.theta0_deg * kDeg},
                                     s.apex_speed_m_per_s, kStep, kStep, Integrator(params));
    ASSERT_TRUE(fd);
    EXPECT_NEAR(Trace(*fd) - 1.0, s.apex_eigenvalue, kFiniteDifferenceBound)
        << c.h << " " << c.theta0_deg;
  }
}

// theta0 -> 0 (docs/validation.md §8): the gait tends to vertical bouncing with x_dot0 -> 0, and
// lambda to the growth per hop of a small forward speed u over a vertical bounce. At first order
// in u the bounce l(t) is unchanged (closed form, below) and theta obeys the linear
//   d/dt[(l^2 + mu) theta_dot] = g l theta,  theta(0) = 0, theta_dot(0) = u / L,
// so lambda_0 = N_22 + |y_dot_td| N_12 / L, with N the map (theta, theta_dot)(0) -> (T_s):
// x_dot' = l_dot_lo theta_lo + L theta_dot_lo. Integrated here by classical RK4.
double VerticalBounceLimit(const HopperParams& params, double h) {
  const RobotParams& r = params.robot;
  const double g = r.gravity_m_per_s2;
  const double L = r.leg_length_m;
  const double mu = params.model.kind == ModelKind::kFull ? r.leg_inertia_kg_m2 / r.mass_kg : 0.0;
  const double omega = std::sqrt(r.stiffness_N_per_m / r.mass_kg);
  const double v0 = std::sqrt(2 * g * (h - L));  // touchdown speed, downwards
  // l(t) = L - (g / omega^2)(1 - cos omega t) - (v0 / omega) sin omega t, back at L when
  // tan(omega t / 2) = -v0 omega / g.
  const double stance = 2.0 / omega * (3.14159265358979323846 - std::atan(v0 * omega / g));
  auto length = [&](double t) {
    return L - g / (omega * omega) * (1 - std::cos(omega * t)) - v0 / omega * std::sin(omega * t);
  };
  auto rate = [&](double t) { return -g / omega * std::sin(omega * t) - v0 * std::cos(omega * t); };
  // State (theta, p = (l^2 + mu) theta_dot): theta' = p / (l^2 + mu), p' = g l theta.
  auto deriv = [&](double t, double th, double p, double& dth, double& dp) {
    const double l = length(t);
    dth = p / (l * l + mu);
    dp = g * l * th;
  };
  constexpr int kSteps = 20000;  // RK4 error ~ (T_s / kSteps)^4 / T_s^4 ~ 1e-17
  const double dt = stance / kSteps;
  double th = 0.0, p = (L * L + mu) * 1.0 / L;  // u = 1
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * dt;
    double k1t, k1p, k2t, k2p, k3t, k3p, k4t, k4p;
    deriv(t, th, p, k1t, k1p);
    deriv(t + dt / 2, th + dt / 2 * k1t, p + dt / 2 * k1p, k2t, k2p);
    deriv(t + dt / 2, th + dt / 2 * k2t, p + dt / 2 * k2p, k3t, k3p);
    deriv(t + dt, th + dt * k3t, p + dt * k3p, k4t, k4p);
    th += dt / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    p += dt / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
  }
  const double theta_dot = p / (L * L + mu);
  return rate(stance) * th + L * theta_dot;  // x_dot' per unit u; rate(stance) = +v0
}

// lambda is even in theta0 (mirror symmetry), so lambda(theta0) = lambda_0 + c2 theta0^2 +
// c4 theta0^4 + ...: two Richardson steps over 2, 1 and 0.5 deg remove both terms,
// (64 lambda(0.5) - 20 lambda(1) + lambda(2)) / 45, leaving O(theta0^6) (measured: 1e-9) and the
// eigenvalues' own errors times sum |weights| / 45 = 1.9.
TEST_P(ApexStabilityTest, SmallAngleLimitIsTheVerticalBounce) {
  const HopperParams params = Params(GetParam());
  for (double h : {0.57, 0.70}) {
    const double limit = VerticalBounceLimit(params, h);
    const double at2 = At(params, h, 2.0).apex_eigenvalue;
    const double at1 = At(params, h, 1.0).apex_eigenvalue;
    const double at05 = At(params, h, 0.5).apex_eigenvalue;
    EXPECT_NEAR((64 * at05 - 20 * at1 + at2) / 45, limit, 2 * testing::kEigenvalueBound) << h;
    // And the approach is quadratic: halving theta0 quarters the gap (to 10 %).
    EXPECT_NEAR((at1 - limit) / (at05 - limit), 4.0, 0.4) << h;
  }
}

// lambda is dimensionless: scaling L and h by s, k/m by 1/s (and I_l by s^2, keeping
// I_l / (m L^2)) leaves every dimensionless group, so lambda, unchanged.
TEST_P(ApexStabilityTest, IsInvariantUnderDimensionalScaling) {
  const HopperParams params = Params(GetParam());
  constexpr double kScale = 2.0;
  HopperParams scaled = params;
  scaled.robot.leg_length_m *= kScale;
  scaled.robot.stiffness_N_per_m /= kScale;
  scaled.robot.leg_inertia_kg_m2 *= kScale * kScale;
  for (const Case c : kCases) {
    const Sample a = At(params, c.h, c.theta0_deg);
    const Sample b = At(scaled, c.h * kScale, c.theta0_deg);
    EXPECT_NEAR(a.apex_eigenvalue, b.apex_eigenvalue, testing::kEigenvalueBound);
  }
}

TEST(ApexStabilitySlip, DependsOnMassAndStiffnessOnlyThroughTheirRatio) {
  HopperParams a = Params(ModelKind::kSlip);
  a.robot.mass_kg = 20;
  a.robot.stiffness_N_per_m = 10000;
  HopperParams b = a;
  b.robot.mass_kg = 30;
  b.robot.stiffness_N_per_m = 15000;
  Workspace workspace;
  const GaitParams gait{0.7, 30 * kDeg};
  // The stance constants hold k/m only, and 10000/20 == 15000/30 exactly: the same bits.
  EXPECT_EQ(ComputeSample(a, gait, workspace).apex_eigenvalue,
            ComputeSample(b, gait, workspace).apex_eigenvalue);
}

TEST_P(ApexStabilityTest, ConvergesAsToleranceTightens) {
  const HopperParams params = Params(GetParam());
  HopperParams tight = params;
  tight.solver.rtol = 1e-12;
  for (const Case c : kCases) {
    EXPECT_NEAR(At(params, c.h, c.theta0_deg).apex_eigenvalue,
                At(tight, c.h, c.theta0_deg).apex_eigenvalue, testing::kEigenvalueBound);
  }
}

// CVODE integrates the stability stance at min(10 rtol, 1e-9) (StabilityRtol); its measured
// error there is 3.2e-7 at worst, inside the same bound.
TEST_P(ApexStabilityTest, CvodeAndArkodeAgree) {
  const HopperParams arkode = Params(GetParam());
  HopperParams cvode = arkode;
  cvode.solver.integrator = IntegratorKind::kCvodeAdams;
  for (const Case c : kCases) {
    EXPECT_NEAR(At(arkode, c.h, c.theta0_deg).apex_eigenvalue,
                At(cvode, c.h, c.theta0_deg).apex_eigenvalue, testing::kEigenvalueBound);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ApexStabilityTest,
                         ::testing::Values(ModelKind::kSlip, ModelKind::kFull),
                         [](const auto& info) { return std::string(Name(info.param)); });

// The passes of several gaits as one system (ComputeApexStabilities: kEnsembleMembers at a
// time, the shared steps no longer than any member's own) against one pass each, over nine
// gaits (a full ensemble and one of a single member, padded). At rtol 1e-10 each is ~4 rtol from
// the exact lambda (docs/validation.md 8.1), so 30 rtol bounds their difference.
TEST_P(ApexStabilityTest, PassesAsOneSystemAgreeWithOnePassEach) {
  const HopperParams params = Params(GetParam());
  const double rtol = 1e-10;
  std::vector<StabilityRequest> requests;
  for (double theta0 : {6.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0}) {
    const Sample s = At(params, theta0 < 30.0 ? 0.57 : 0.70, theta0);
    requests.push_back({GaitParams{theta0 < 30.0 ? 0.57 : 0.70, theta0 * kDeg},
                        s.apex_speed_m_per_s, 0.5 * s.stance_time_s});
  }
  const std::vector<ApexStability> together =
      ComputeApexStabilities(params, requests, Integrator(params), rtol);
  ASSERT_EQ(together.size(), requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const StabilityRequest& r = requests[i];
    const ApexStability alone = ComputeApexStability(params, r.gait, r.apex_speed_m_per_s,
                                                     r.mid_stance_s, Integrator(params), rtol);
    ASSERT_EQ(together[i].status, StabilityStatus::kOk) << i;
    ASSERT_EQ(alone.status, StabilityStatus::kOk) << i;
    EXPECT_NEAR(together[i].eigenvalue, alone.eigenvalue, 30 * rtol) << i;
    // Shared steps: every member takes the ensemble's, at least as many as its own.
    EXPECT_GE(together[i].steps, alone.steps) << i;
  }
}

// A line's samples with their stability deferred and then filled together are the samples
// computed one by one, but for lambda's last bits.
TEST_P(ApexStabilityTest, DeferredStabilityFillsWhatComputeSampleWould) {
  const HopperParams params = Params(GetParam());
  std::vector<GaitParams> gaits;
  std::vector<Sample> deferred;
  for (double theta0 = 10.0; theta0 <= 22.0; theta0 += 1.5) {
    gaits.push_back(GaitParams{0.57, theta0 * kDeg});
    deferred.push_back(ComputeSample(params, gaits.back(), workspace_, std::nullopt,
                                     StabilityTiming::kDeferred));
    EXPECT_EQ(deferred.back().stability, StabilityStatus::kNotRequested);
  }
  FillStabilities(params, gaits, deferred, workspace_);
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    const Sample now = ComputeSample(params, gaits[i], workspace_);
    EXPECT_EQ(deferred[i].energy_per_metre_J_per_m, now.energy_per_metre_J_per_m);
    ASSERT_EQ(deferred[i].stability, StabilityStatus::kOk);
    // Both passes at StabilityRtol (1e-8 here), each within ~7e-8 of the exact lambda.
    EXPECT_NEAR(deferred[i].apex_eigenvalue, now.apex_eigenvalue, 2e-7) << i;
    EXPECT_EQ(deferred[i].self_stable, now.self_stable) << i;
  }
}

TEST(ApexStabilityOptions, OffCostsNothingAndChangesNoOtherNumber) {
  HopperParams on = Params(ModelKind::kFull);
  HopperParams off = on;
  off.solver.stability = false;
  Workspace workspace;
  const GaitParams gait{0.57, 17 * kDeg};
  const Sample a = ComputeSample(on, gait, workspace);
  const Sample b = ComputeSample(off, gait, workspace);
  EXPECT_EQ(b.stability, StabilityStatus::kNotRequested);
  EXPECT_EQ(b.stats.stability_steps, 0);
  EXPECT_EQ(b.apex_eigenvalue, 0.0);
  EXPECT_FALSE(b.self_stable);
  EXPECT_GT(a.stats.stability_steps, 0);
  EXPECT_EQ(a.apex_speed_m_per_s, b.apex_speed_m_per_s);
  EXPECT_EQ(a.energy_per_metre_J_per_m, b.energy_per_metre_J_per_m);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
}

TEST(ApexStabilityOptions, AtRestTouchdownHasNoEigenvalue) {
  HopperParams params = Params(ModelKind::kFull);
  params.model.touchdown = TouchdownKind::kAtRest;
  Workspace workspace;
  const Sample s = ComputeSample(params, GaitParams{0.57, 17 * kDeg}, workspace);
  ASSERT_EQ(s.status, SampleStatus::kOk);
  EXPECT_EQ(s.stability, StabilityStatus::kNotDefined);
  EXPECT_EQ(s.stats.stability_steps, 0);
  EXPECT_FALSE(s.self_stable);
}

TEST(ApexStabilityOptions, StabilityRtolFollowsTheIntegrator) {
  SolverOptions arkode;
  EXPECT_DOUBLE_EQ(StabilityRtol(arkode), 1e-8);  // min(100 * 1e-10, 1e-8)
  arkode.rtol = 1e-12;
  EXPECT_EQ(StabilityRtol(arkode), 100 * 1e-12);
  SolverOptions cvode;
  cvode.integrator = IntegratorKind::kCvodeAdams;
  EXPECT_EQ(StabilityRtol(cvode), 1e-9);
  cvode.rtol = 1e-6;
  EXPECT_EQ(StabilityRtol(cvode), 1e-9);
}

}  // namespace
}  // namespace hopsweep::model
