// Correction-surface benchmark (issue 4 §5): one synthetic surface system, [A; sqrt(lambda) D] with
// >= 10^6 data rows over a 4-axis grid of >= 10^4 nodes, solved in the same run by SuiteSparseQR
// (the production LeastSquaresSolver: SPQR's own x = A\b, Householder vectors not kept), Eigen's
// SPQR wrapper (the previous production path: same SPQR, but it keeps H for a later Q^T b),
// Eigen's SparseQR (COLAMD ordering) and a CHOLMOD normal-equations solve
// (A^T A + lambda D^T D) c = A^T 1. Each solver runs in a forked child so its time and peak memory
// (wait4's ru_maxrss) are its own; the child starts from the parent's memory (the system, shared
// copy-on-write), reported as the baseline. Eigen SparseQR and the Eigen SPQR wrapper run only up
// to --eigen-max-rows / --wrapper-max-rows rows, and every child is killed after --timeout seconds.
//
// Run: build/tests/bench/fit_bench [--rows 1000000] [--nodes-per-axis 10] [--eigen-max-rows N]
//      [--wrapper-max-rows N] [--timeout 150] [--sizes 125000,250000,...]
//      [--spqr-ordering default|colamd|amd|metis|bestamd|best]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/CholmodSupport>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseQR>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "client/analysis/surface_fit.h"

namespace {

using hopsweep::analysis::SparseMatrix;
namespace an = hopsweep::analysis;

constexpr double kLambda = 1e-2;  // a mid-grid GCV value for this system's scale
constexpr unsigned kSeed = 2024;

struct Outcome {
  bool ok = false;
  std::string why;
  double seconds = 0;
  long peak_kb = 0;
  Eigen::VectorXd x;
};

long RssKb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      status >> kb;
      return kb;
    }
  }
  return 0;
}

// Runs solve() in a child; the child sends back its wall time and the solution through a pipe.
template <typename Solve>
Outcome InChild(Solve solve, long nodes, int timeout_s) {
  int fd[2];
  if (pipe(fd) != 0) std::abort();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    alarm(static_cast<unsigned>(timeout_s));
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::VectorXd x = solve();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (write(fd[1], &s, sizeof s) != sizeof s) _exit(3);
    const auto bytes = static_cast<ssize_t>(sizeof(double) * static_cast<std::size_t>(x.size()));
    const char* p = reinterpret_cast<const char*>(x.data());
    for (ssize_t done = 0; done < bytes;) {
      const ssize_t n = write(fd[1], p + done, static_cast<std::size_t>(bytes - done));
      if (n <= 0) _exit(3);
      done += n;
    }
    _exit(0);
  }
  close(fd[1]);
  Outcome o;
  o.x.resize(nodes);
  std::vector<char> buffer(sizeof(double) * (1 + static_cast<std::size_t>(nodes)));
  std::size_t got = 0;
  for (ssize_t n; (n = read(fd[0], buffer.data() + got, buffer.size() - got)) > 0;) got += static_cast<std::size_t>(n);
  close(fd[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  o.peak_kb = usage.ru_maxrss;
  if (WIFSIGNALED(status)) {
    o.why = WTERMSIG(status) == SIGALRM ? "timeout > " + std::to_string(timeout_s) + " s" : strsignal(WTERMSIG(status));
    return o;
  }
  if (got != buffer.size()) {
    o.why = WIFEXITED(status) && WEXITSTATUS(status) == 4 ? "solver reported failure (rank or out of memory)" : "child failed";
    return o;
  }
  std::memcpy(&o.seconds, buffer.data(), sizeof(double));
  std::memcpy(o.x.data(), buffer.data() + sizeof(double), sizeof(double) * static_cast<std::size_t>(nodes));
  o.ok = true;
  return o;
}

std::vector<an::SurfacePoint> Points(long rows, const std::vector<an::SurfaceAxis>& axes) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<std::uniform_real_distribution<double>> u;
  for (const auto& a : axes) u.emplace_back(a.nodes.front(), a.nodes.back());
  std::vector<an::SurfacePoint> points(static_cast<std::size_t>(rows));
  for (auto& p : points) {
    for (std::size_t a = 0; a < 4; ++a) p.x[a] = u[a](rng);
    const double m = p.x[0], k = p.x[1], L = p.x[2], h = p.x[3];
    p.theta_an_rad = std::pow(m * 9.81 * (h - L) / (k * L * L), 0.25);
    const double c = 1.2 + 0.05 * std::sin(m / 8.0) + 0.03 * std::cos(k / 6000.0) + 0.2 * (h - 0.7) - 0.1 * (L - 0.5);
    p.theta_num_rad = c * p.theta_an_rad * (1.0 + noise(rng));
  }
  return points;
}

std::vector<double> Linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

void Report(const char* name, long rows, const Outcome& o, const Outcome* reference, long baseline_kb) {
  if (!o.ok) {
    std::printf("%-24s rows %8ld  %s\n", name, rows, o.why.c_str());
    return;
  }
  std::printf("%-24s rows %8ld  time %8.2f s  peak RSS %7.0f MB (+%6.0f MB over the system)", name, rows, o.seconds,
              o.peak_kb / 1024.0, (o.peak_kb - baseline_kb) / 1024.0);
  if (reference && reference->ok) {
    std::printf("  time/SPQR %6.2f  mem/SPQR %5.2f  max|x - x_spqr| %.1e", o.seconds / reference->seconds,
                static_cast<double>(o.peak_kb - baseline_kb) / static_cast<double>(reference->peak_kb - baseline_kb),
                (o.x - reference->x).cwiseAbs().maxCoeff());
  }
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  long rows = 1'000'000, eigen_max_rows = 1'000'000;
  int per_axis = 10, timeout_s = 150;
  long wrapper_max_rows = 100'000;
  an::QrOrdering ordering = an::QrOrdering::kMetis;  // the production default
  std::vector<long> sizes;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--rows") rows = std::atol(argv[i + 1]);
    else if (flag == "--nodes-per-axis") per_axis = std::atoi(argv[i + 1]);
    else if (flag == "--eigen-max-rows") eigen_max_rows = std::atol(argv[i + 1]);
    else if (flag == "--timeout") timeout_s = std::atoi(argv[i + 1]);
    else if (flag == "--wrapper-max-rows") wrapper_max_rows = std::atol(argv[i + 1]);
    else if (flag == "--spqr-ordering") {
      bool known = false;
      for (auto o : {an::QrOrdering::kDefault, an::QrOrdering::kColamd, an::QrOrdering::kAmd, an::QrOrdering::kMetis,
                     an::QrOrdering::kBestAmd, an::QrOrdering::kBest}) {
        if (an::Name(o) == argv[i + 1]) ordering = o, known = true;
      }
      if (!known) {
        std::fprintf(stderr, "unknown --spqr-ordering %s\n", argv[i + 1]);
        return 2;
      }
    }
    else if (flag == "--sizes") {
      for (char* s = std::strtok(argv[i + 1], ","); s; s = std::strtok(nullptr, ",")) sizes.push_back(std::atol(s));
    } else {
      std::fprintf(stderr, "unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  if (sizes.empty()) sizes = {rows};
  const std::vector<an::SurfaceAxis> axes = {{"m", 0, Linspace(5, 30, per_axis)}, {"k", 1, Linspace(4000, 20000, per_axis)},
                                             {"L", 2, Linspace(0.4, 0.5, per_axis)}, {"h", 3, Linspace(0.6, 0.85, per_axis)}};
  bool eigen_alive = true;
  for (long n : sizes) {
    const auto points = Points(n, axes);
    const an::SurfaceDesign design = an::BuildSurfaceDesign(points, axes);
    const SparseMatrix system = an::StackedSystem(design, kLambda);
    const Eigen::VectorXd rhs = an::StackedRhs(design);
    const long nodes = system.cols();
    const long baseline = RssKb();
    std::printf("system: %ld data rows + %ld penalty rows, %ld nodes, %ld nonzeros, lambda %g; baseline RSS %.0f MB\n", n,
                static_cast<long>(design.penalty.rows()), nodes, static_cast<long>(system.nonZeros()), kLambda,
                baseline / 1024.0);
    const Outcome spqr = InChild([&] {
      auto solver = an::LeastSquaresSolver::Create(an::LeastSquaresSolver::Kind::kSuiteSparseQR, ordering);
      const an::LeastSquaresSolution x = solver->Solve(system, rhs);
      if (x.rank < nodes) _exit(4);  // the benchmark system has full column rank
      return x.x;
    }, nodes, timeout_s);
    const std::string spqr_name = "SuiteSparseQR " + std::string(an::Name(ordering));
    Report(spqr_name.c_str(), n, spqr, nullptr, baseline);
    if (n <= wrapper_max_rows) {
      // The previous production path: Eigen's SPQR wrapper, which keeps the Householder vectors.
      const Outcome wrapper = InChild([&] {
        Eigen::SPQR<SparseMatrix> qr;
        qr.setSPQROrdering(SPQR_ORDERING_DEFAULT);
        qr.compute(system);
        if (qr.info() != Eigen::Success) _exit(4);
        const Eigen::VectorXd x = qr.solve(rhs);
        return x;
      }, nodes, timeout_s);
      Report("Eigen SPQR wrapper", n, wrapper, &spqr, baseline);
    }
    const Outcome normal = InChild([&] {
      const SparseMatrix g = SparseMatrix(design.data.transpose() * design.data) +
                             kLambda * SparseMatrix(design.penalty.transpose() * design.penalty);
      Eigen::CholmodSupernodalLLT<SparseMatrix> llt(g);
      const Eigen::VectorXd x = llt.solve(design.data.transpose() * Eigen::VectorXd::Ones(n));
      return x;
    }, nodes, timeout_s);
    Report("CHOLMOD normal eqs", n, normal, &spqr, baseline);
    if (eigen_alive && n <= eigen_max_rows) {
      const Outcome eigen = InChild([&] {
        Eigen::SparseQR<SparseMatrix, Eigen::COLAMDOrdering<long>> qr(system);
        const Eigen::VectorXd x = qr.solve(rhs);
        return x;
      }, nodes, timeout_s);
      Report("Eigen SparseQR (COLAMD)", n, eigen, &spqr, baseline);
      eigen_alive = eigen.ok;
    }
  }
  return 0;
}
