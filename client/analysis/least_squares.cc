#include "client/analysis/least_squares.h"

#include <SuiteSparseQR.hpp>
#include <stdexcept>
#include <string>

#include "core/model/enum_names.h"

namespace hopsweep::analysis {
namespace {

// Owns one cholmod_common (long-index interface, as SPQR's C++ API requires); every CHOLMOD/SPQR
// failure is read from its status in one place.
class CholmodCommon {
 public:
  CholmodCommon() {
    if (!cholmod_l_start(&cc_)) throw std::runtime_error("cholmod_l_start failed");
  }
  ~CholmodCommon() { cholmod_l_finish(&cc_); }
  CholmodCommon(const CholmodCommon&) = delete;
  CholmodCommon& operator=(const CholmodCommon&) = delete;
  cholmod_common* get() { return &cc_; }
  void Check(const char* what) const {
    if (cc_.status < CHOLMOD_OK) {
      throw std::runtime_error(std::string("SuiteSparseQR ") + what + " failed (CHOLMOD status " +
                               std::to_string(cc_.status) + (cc_.status == CHOLMOD_OUT_OF_MEMORY ? ": out of memory)" : ")"));
    }
  }

 private:
  cholmod_common cc_{};
};

// A dense result freed with the common that made it.
struct DenseDeleter {
  cholmod_common* cc;
  void operator()(cholmod_dense* d) const { cholmod_l_free_dense(&d, cc); }
};

int SpqrOrdering(QrOrdering o) {
  switch (o) {
    case QrOrdering::kDefault: return SPQR_ORDERING_DEFAULT;
    case QrOrdering::kColamd: return SPQR_ORDERING_COLAMD;
    case QrOrdering::kAmd: return SPQR_ORDERING_AMD;
    case QrOrdering::kMetis: return SPQR_ORDERING_METIS;
    case QrOrdering::kBestAmd: return SPQR_ORDERING_BESTAMD;
    case QrOrdering::kBest: return SPQR_ORDERING_BEST;
  }
  return SPQR_ORDERING_DEFAULT;
}

// Read-only CHOLMOD views of Eigen storage (no copy; SPQR does not modify its inputs). The sparse
// view needs a compressed matrix.
cholmod_sparse View(const SparseMatrix& a) {
  cholmod_sparse v{};
  v.nrow = static_cast<std::size_t>(a.rows());
  v.ncol = static_cast<std::size_t>(a.cols());
  v.nzmax = static_cast<std::size_t>(a.nonZeros());
  v.p = const_cast<long*>(a.outerIndexPtr());
  v.i = const_cast<long*>(a.innerIndexPtr());
  v.x = const_cast<double*>(a.valuePtr());
  v.stype = 0;
  v.itype = CHOLMOD_LONG;
  v.xtype = CHOLMOD_REAL;
  v.dtype = CHOLMOD_DOUBLE;
  v.sorted = 1;
  v.packed = 1;  // callers pass compressed matrices
  return v;
}

cholmod_dense View(const Eigen::VectorXd& b) {
  cholmod_dense v{};
  v.nrow = v.d = static_cast<std::size_t>(b.size());
  v.ncol = 1;
  v.nzmax = static_cast<std::size_t>(b.size());
  v.x = const_cast<double*>(b.data());
  v.xtype = CHOLMOD_REAL;
  v.dtype = CHOLMOD_DOUBLE;
  return v;
}

class SuiteSparseQrSolver final : public LeastSquaresSolver {
 public:
  explicit SuiteSparseQrSolver(QrOrdering ordering) : ordering_(SpqrOrdering(ordering)) {}

  LeastSquaresSolution Solve(const SparseMatrix& a_in, const Eigen::VectorXd& b) override {
    if (b.size() != a_in.rows()) throw std::invalid_argument("least squares: b has the wrong length");
    SparseMatrix compressed;
    const SparseMatrix* a = &a_in;
    if (!a_in.isCompressed()) {
      compressed = a_in;
      compressed.makeCompressed();
      a = &compressed;
    }
    CholmodCommon cc;
    cholmod_sparse av = View(*a);
    cholmod_dense bv = View(b);
    cholmod_dense* x_raw = nullptr;
    // getCTX = 2: return X = A\B. No R, E, H requested: Householder vectors are not kept.
    // tol SPQR_DEFAULT_TOL: columns with norm <= 20 (m + n) eps max_j ||A_j|| count as dependent.
    const SuiteSparse_long rank = SuiteSparseQR<double>(ordering_, SPQR_DEFAULT_TOL, a->cols(), 2, &av, nullptr, &bv,
                                                        nullptr, &x_raw, nullptr, nullptr, nullptr, nullptr, nullptr,
                                                        cc.get());
    const std::unique_ptr<cholmod_dense, DenseDeleter> x(x_raw, DenseDeleter{cc.get()});
    cc.Check("factorisation");
    if (rank < 0 || !x) throw std::runtime_error("SuiteSparseQR factorisation failed");
    LeastSquaresSolution s;
    s.x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x->x), a->cols());
    s.rank = rank;
    s.residual_norm = (*a * s.x - b).norm();
    return s;
  }

 private:
  int ordering_;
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

std::unique_ptr<LeastSquaresSolver> LeastSquaresSolver::Create(Kind kind, QrOrdering ordering) {
  if (kind == Kind::kSuiteSparseQR) return std::make_unique<SuiteSparseQrSolver>(ordering);
  return std::make_unique<DenseQrSolver>();
}

namespace {
constexpr model::EnumNames<LeastSquaresSolver::Kind, 2> kSolverNames = {{
    {LeastSquaresSolver::Kind::kSuiteSparseQR, "suitesparse_qr"},
    {LeastSquaresSolver::Kind::kDenseQR, "dense_qr"},
}};
constexpr model::EnumNames<QrOrdering, 6> kOrderings = {{
    {QrOrdering::kDefault, "default"},
    {QrOrdering::kColamd, "colamd"},
    {QrOrdering::kAmd, "amd"},
    {QrOrdering::kMetis, "metis"},
    {QrOrdering::kBestAmd, "bestamd"},
    {QrOrdering::kBest, "best"},
}};
}  // namespace

std::string_view Name(LeastSquaresSolver::Kind kind) { return model::NameIn(kSolverNames, kind); }
std::string_view Name(QrOrdering o) { return model::NameIn(kOrderings, o); }

}  // namespace hopsweep::analysis
