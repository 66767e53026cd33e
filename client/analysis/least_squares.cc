#include "client/analysis/least_squares.h"

#include <Eigen/SPQRSupport>
#include <stdexcept>

namespace hopsweep::analysis {
namespace {

class SuiteSparseQrSolver final : public LeastSquaresSolver {
 public:
  LeastSquaresSolution Solve(const SparseMatrix& a, const Eigen::VectorXd& b) override {
    Eigen::SPQR<SparseMatrix> qr;
    qr.compute(a);
    if (qr.info() != Eigen::Success) throw std::runtime_error("SuiteSparseQR factorisation failed");
    LeastSquaresSolution s;
    s.x = qr.solve(b);
    s.rank = qr.rank();
    s.residual_norm = (a * s.x - b).norm();
    return s;
  }
};

class DenseQrSolver final : public LeastSquaresSolver {
 public:
  LeastSquaresSolution Solve(const SparseMatrix& a, const Eigen::VectorXd& b) override {
    const Eigen::MatrixXd dense(a);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(dense);
    LeastSquaresSolution s;
    s.x = qr.solve(b);
    s.rank = qr.rank();
    s.residual_norm = (dense * s.x - b).norm();
    return s;
  }
};

}  // namespace

std::unique_ptr<LeastSquaresSolver> LeastSquaresSolver::Create(Kind kind) {
  if (kind == Kind::kSuiteSparseQR) return std::make_unique<SuiteSparseQrSolver>();
  return std::make_unique<DenseQrSolver>();
}

std::string_view Name(LeastSquaresSolver::Kind kind) {
  return kind == LeastSquaresSolver::Kind::kSuiteSparseQR ? "suitesparse_qr" : "dense_qr";
}

}  // namespace hopsweep::analysis
