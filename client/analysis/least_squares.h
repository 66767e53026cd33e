#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string_view>

// Sparse linear least squares, min ||A x - b||, behind one small interface with two
// implementations: SuiteSparseQR (the production solver; Eigen's SPQR wrapper owns the CHOLMOD
// common and frees it, RAII) and a dense Eigen column-pivoting QR used as the test reference.
// Both report the numerical rank, so a rank-deficient design is detected, never silently solved.

namespace hopsweep::analysis {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, long>;

struct LeastSquaresSolution {
  Eigen::VectorXd x;
  long rank = 0;
  double residual_norm = 0;  // ||A x - b||
};

class LeastSquaresSolver {
 public:
  enum class Kind { kSuiteSparseQR, kDenseQR };
  virtual ~LeastSquaresSolver() = default;
  virtual LeastSquaresSolution Solve(const SparseMatrix& a, const Eigen::VectorXd& b) = 0;
  static std::unique_ptr<LeastSquaresSolver> Create(Kind kind);
};

std::string_view Name(LeastSquaresSolver::Kind kind);

}  // namespace hopsweep::analysis
