#include "client/analysis/fits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hopsweep::analysis {
namespace {

std::vector<FitPoint> Grid(double c, double alpha, double beta, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> eps(0.0, noise);
  std::vector<FitPoint> points;
  for (double m : {5.0, 10.0, 20.0, 30.0}) {
    for (double k : {4000.0, 10000.0, 20000.0}) {
      for (double h_d : {0.1, 0.2, 0.3}) {
        const double an = std::pow(m * 9.81 * h_d / (k * 0.25), 0.25);
        const double power = c * std::pow(m, alpha) * std::pow(k, beta) * std::pow(h_d, 0.25);
        // For the global fit theta_num = c theta_an; for the power law the exponents vary.
        const double num = (alpha == 0.25 && beta == -0.25 ? c * an : power) * (1.0 + eps(rng));
        points.push_back({num, an, m, k, h_d, 0.5});
      }
    }
  }
  return points;
}

TEST(GlobalFactor, RecoversAnExactFactor) {
  const auto points = Grid(1.2, 0.25, -0.25, 0.0, 1);
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  const Fit fit = FitGlobalFactor(points, *solver);
  ASSERT_EQ(fit.names, std::vector<std::string>{"c"});
  EXPECT_NEAR(fit.values[0], 1.2, 1e-12);  // exact data: round-off only
  EXPECT_LT(fit.max_abs_relative_residual, 1e-12);
}

TEST(GlobalFactor, RecoversANoisyFactorWithinItsStandardError) {
  const auto points = Grid(1.2, 0.25, -0.25, 0.01, 2);  // 1 % relative noise, 36 cells
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  const Fit fit = FitGlobalFactor(points, *solver);
  // Expected standard error ~ 1.2 * 0.01 / sqrt(36) = 0.002; the estimate must agree and the
  // truth must lie within 3 of them (fails by chance with probability 0.3 %, fixed seed).
  EXPECT_NEAR(fit.stderrs[0], 0.002, 0.001);
  EXPECT_NEAR(fit.values[0], 1.2, 3 * fit.stderrs[0]);
}

TEST(PowerLaw, RecoversKnownExponentsAndDropsTheConstantLegLength) {
  const auto points = Grid(0.9, 0.3, -0.2, 0.0, 3);
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  const Fit fit = FitPowerLaw(points, *solver);
  ASSERT_EQ(fit.names, (std::vector<std::string>{"log_C", "alpha_m", "beta_k", "gamma_h_d"}));
  EXPECT_NEAR(fit.values[1], 0.3, 1e-10);
  EXPECT_NEAR(fit.values[2], -0.2, 1e-10);
  EXPECT_NEAR(fit.values[3], 0.25, 1e-10);
  EXPECT_NEAR(std::exp(fit.values[0]), 0.9, 1e-10);
  // L = 0.5 everywhere and no motor given: reported, not solved for.
  ASSERT_EQ(fit.dropped.size(), 4u);
  EXPECT_NE(fit.dropped[0].find("delta_L"), std::string::npos);
  EXPECT_NE(fit.dropped[1].find("epsilon_km"), std::string::npos);
}

// When motors vary, their terms join the power law: theta ~ g_e^zeta r^eta is recovered.
TEST(PowerLaw, RecoversMotorExponentsWhenMotorsVary) {
  std::vector<FitPoint> points;
  for (double m : {5.0, 20.0}) {
    for (double k : {4000.0, 20000.0}) {
      for (double ge : {20.0, 50.0, 80.0}) {
        for (double r : {2.0, 4.0}) {
          const double num = 0.9 * std::pow(m, 0.25) * std::pow(k, -0.25) * std::pow(ge, -0.1) * std::pow(r, 0.05);
          points.push_back({num, 1.0, m, k, 0.2, 0.5, 0.04, ge, r});
        }
      }
    }
  }
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  const Fit fit = FitPowerLaw(points, *solver);
  ASSERT_EQ(fit.names, (std::vector<std::string>{"log_C", "alpha_m", "beta_k", "zeta_ge", "eta_r"}));
  EXPECT_NEAR(fit.values[3], -0.1, 1e-10);  // exact data: round-off only
  EXPECT_NEAR(fit.values[4], 0.05, 1e-10);
  FitPoint probe = points[5];
  EXPECT_NEAR(Predict(fit, probe), probe.theta_num_rad, 1e-12);
}

TEST(PowerLaw, SpqrAndDenseReferenceAgree) {
  const auto points = Grid(1.1, 0.26, -0.24, 0.02, 4);
  auto spqr = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  auto dense = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kDenseQR);
  const Fit a = FitPowerLaw(points, *spqr);
  const Fit b = FitPowerLaw(points, *dense);
  for (std::size_t j = 0; j < a.values.size(); ++j) EXPECT_NEAR(a.values[j], b.values[j], 1e-10);
}

TEST(PowerLaw, DependentAxesAreARankError) {
  // k = 1000 m in every cell: log k and log m are collinear with the intercept.
  std::vector<FitPoint> points;
  for (double m : {5.0, 10.0, 20.0}) {
    for (double h_d : {0.1, 0.2}) points.push_back({0.3, 0.25, m, 1000.0 * m, h_d, 0.5});
  }
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  try {
    FitPowerLaw(points, *solver);
    FAIL() << "a rank-deficient design was solved";
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("rank-deficient"), std::string::npos);
  }
}

TEST(Fits, TooFewCellsIsAnError) {
  const std::vector<FitPoint> one = {{0.3, 0.25, 10, 10000, 0.2, 0.5}};
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kDenseQR);
  EXPECT_THROW(FitGlobalFactor(one, *solver), FitError);
}

}  // namespace
}  // namespace hopsweep::analysis
