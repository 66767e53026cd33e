#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <string_view>

// Sparse linear least squares, min ||A x - b||, behind one small interface with two
// implementations: SuiteSparseQR (the production solver, through SPQR's own C++ API with an
// RAII-owned cholmod_common) and a dense Eigen column-pivoting QR used as the test reference.
// Both report the numerical rank, so a rank-deficient design is detected, never silently solved.
//
// The SuiteSparseQR solve is x = A\b in one call: Q^T b is applied front by front during the
// factorisation and the Householder vectors are discarded as it goes, so neither Q nor H is ever
// stored (storing H, as Eigen's SPQR wrapper does, dominates memory for tall systems and ran a
// 10^6 x 10^4 surface system out of 23 GB).

namespace hopsweep::analysis {

// SuiteSparse_long indices: SPQR's C++ API is the long-index (cholmod_l) interface only.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, long>;

struct LeastSquaresSolution {
  Eigen::VectorXd x;
  long rank = 0;
  double residual_norm = 0;  // ||A x - b||
};

// Fill-reducing column orderings of SuiteSparseQR (SPQR_ORDERING_*). kDefault is SPQR's own
// choice (COLAMD, or AMD(A^T A) for some shapes); kMetis is nested dissection of A^T A.
enum class QrOrdering { kDefault, kColamd, kAmd, kMetis, kBestAmd, kBest };

class LeastSquaresSolver {
 public:
  enum class Kind { kSuiteSparseQR, kDenseQR };
  virtual ~LeastSquaresSolver() = default;
  virtual LeastSquaresSolution Solve(const SparseMatrix& a, const Eigen::VectorXd& b) = 0;
  // ordering: SuiteSparseQR only (the dense QR pivots columns itself).
  static std::unique_ptr<LeastSquaresSolver> Create(Kind kind, QrOrdering ordering = QrOrdering::kMetis);
};

std::string_view Name(LeastSquaresSolver::Kind kind);
std::string_view Name(QrOrdering ordering);

}  // namespace hopsweep::analysis
