#include "client/analysis/least_squares.h"

#include <gtest/gtest.h>

#include <random>

namespace hopsweep::analysis {
namespace {

// A random sparse, well-conditioned overdetermined system.
SparseMatrix RandomSystem(long rows, long cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double, long>> t;
  for (long j = 0; j < cols; ++j) t.emplace_back(j, j, 2.0 + value(rng));  // full column rank
  for (long i = 0; i < rows; ++i) {
    for (int n = 0; n < 3; ++n) t.emplace_back(i, static_cast<long>(rng() % static_cast<unsigned>(cols)), value(rng));
  }
  SparseMatrix a(rows, cols);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

TEST(LeastSquares, SuiteSparseQrAgreesWithTheDenseReference) {
  std::mt19937 rng(7);
  const SparseMatrix a = RandomSystem(200, 30, rng);
  Eigen::VectorXd b = Eigen::VectorXd::Random(200);
  auto spqr = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  auto dense = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kDenseQR);
  const LeastSquaresSolution s = spqr->Solve(a, b);
  const LeastSquaresSolution d = dense->Solve(a, b);
  EXPECT_EQ(s.rank, 30);
  EXPECT_EQ(d.rank, 30);
  // Both are backward-stable QR solves of a system with condition number ~10: each solution is
  // within ~cond * eps of the exact one, so they agree to a few hundred ulps of |x| ~ 1. 1e-10
  // bounds that by orders of magnitude while a wrong solve (a lost column or row) moves x by O(1).
  EXPECT_LT((s.x - d.x).norm(), 1e-10);
  EXPECT_NEAR(s.residual_norm, d.residual_norm, 1e-10);
}

TEST(LeastSquares, ExactSystemIsSolvedExactly) {
  std::mt19937 rng(11);
  const SparseMatrix a = RandomSystem(50, 8, rng);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(8, -2.0, 3.0);
  const Eigen::VectorXd b = a * x;
  const LeastSquaresSolution s =
      LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR)->Solve(a, b);
  EXPECT_LT((s.x - x).norm(), 1e-12);  // round-off only
  EXPECT_LT(s.residual_norm, 1e-12);
}

TEST(LeastSquares, RankDeficiencyIsReported) {
  // Two identical columns: rank 2 of 3.
  SparseMatrix a(10, 3);
  std::vector<Eigen::Triplet<double, long>> t;
  for (long i = 0; i < 10; ++i) {
    t.emplace_back(i, 0, 1.0);
    t.emplace_back(i, 1, static_cast<double>(i));
    t.emplace_back(i, 2, static_cast<double>(i));
  }
  a.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(10);
  for (auto kind : {LeastSquaresSolver::Kind::kSuiteSparseQR, LeastSquaresSolver::Kind::kDenseQR}) {
    EXPECT_EQ(LeastSquaresSolver::Create(kind)->Solve(a, b).rank, 2) << Name(kind);
  }
}

}  // namespace
}  // namespace hopsweep::analysis
