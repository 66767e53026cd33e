#include "client/analysis/fits.h"

#include <cmath>

namespace hopsweep::analysis {
namespace {

// Spread below which an axis counts as constant (relative, in log space): well above round-off.
constexpr double kConstantAxis = 1e-12;

Fit Solve(const std::vector<std::vector<double>>& columns, const std::vector<std::string>& names,
          const Eigen::VectorXd& b, LeastSquaresSolver& solver) {
  const long n = b.size();
  const long p = static_cast<long>(columns.size());
  if (n <= p) {
    throw FitError("need more cells than coefficients: " + std::to_string(n) + " cells for " +
                   std::to_string(p) + " coefficients");
  }
  SparseMatrix a(n, p);
  std::vector<Eigen::Triplet<double, long>> triplets;
  for (long j = 0; j < p; ++j) {
    for (long i = 0; i < n; ++i) triplets.emplace_back(i, j, columns[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)]);
  }
  a.setFromTriplets(triplets.begin(), triplets.end());
  const LeastSquaresSolution s = solver.Solve(a, b);
  if (s.rank < p) {
    throw FitError("the design is rank-deficient (rank " + std::to_string(s.rank) + " of " +
                   std::to_string(p) + "): some of the terms are linearly dependent in this data");
  }
  const Eigen::MatrixXd dense(a);
  const double sigma2 = s.residual_norm * s.residual_norm / static_cast<double>(n - p);
  const Eigen::MatrixXd covariance = sigma2 * (dense.transpose() * dense).inverse();
  Fit fit;
  fit.names = names;
  fit.observations = n;
  for (long j = 0; j < p; ++j) {
    fit.values.push_back(s.x(j));
    fit.stderrs.push_back(std::sqrt(covariance(j, j)));
  }
  return fit;
}

void FillResiduals(Fit& fit, std::span<const FitPoint> points) {
  double sum = 0;
  for (const FitPoint& p : points) {
    const double r = (p.theta_num_rad - Predict(fit, p)) / p.theta_num_rad;
    sum += r * r;
    fit.max_abs_relative_residual = std::max(fit.max_abs_relative_residual, std::abs(r));
  }
  fit.rms_relative_residual = std::sqrt(sum / static_cast<double>(points.size()));
}

}  // namespace

Fit FitGlobalFactor(std::span<const FitPoint> points, LeastSquaresSolver& solver) {
  // Relative error (theta_num - c theta_an) / theta_num = 1 - c (theta_an / theta_num).
  std::vector<double> column;
  Eigen::VectorXd b = Eigen::VectorXd::Ones(static_cast<long>(points.size()));
  for (const FitPoint& p : points) column.push_back(p.theta_an_rad / p.theta_num_rad);
  Fit fit = Solve({column}, {"c"}, b, solver);
  FillResiduals(fit, points);
  return fit;
}

Fit FitPowerLaw(std::span<const FitPoint> points, LeastSquaresSolver& solver) {
  struct Term {
    const char* name;
    double (*value)(const FitPoint&);
  };
  const Term terms[] = {{"alpha_m", [](const FitPoint& p) { return std::log(p.m_kg); }},
                        {"beta_k", [](const FitPoint& p) { return std::log(p.k_N_per_m); }},
                        {"gamma_h_d", [](const FitPoint& p) { return std::log(p.h_d_m); }},
                        {"delta_L", [](const FitPoint& p) { return std::log(p.L_m); }},
                        {"epsilon_km", [](const FitPoint& p) { return std::log(p.km_Nm_per_A); }},
                        {"zeta_ge", [](const FitPoint& p) { return std::log(p.ge_rad_per_m); }},
                        {"eta_r", [](const FitPoint& p) { return std::log(p.r_ohm); }}};
  std::vector<std::vector<double>> columns = {std::vector<double>(points.size(), 1.0)};
  std::vector<std::string> names = {"log_C"};
  std::vector<std::string> dropped;
  for (const Term& t : terms) {
    std::vector<double> column;
    for (const FitPoint& p : points) column.push_back(t.value(p));
    if (!std::all_of(column.begin(), column.end(), [](double v) { return std::isfinite(v); })) {
      dropped.push_back(std::string(t.name) + ": its axis has values <= 0 (no logarithm)");
      continue;
    }
    const auto [lo, hi] = std::minmax_element(column.begin(), column.end());
    if (column.empty() || *hi - *lo <= kConstantAxis * std::max(1.0, std::abs(*hi))) {
      // A constant axis is collinear with the intercept: reported, not solved for.
      dropped.push_back(std::string(t.name) + ": its axis is constant in this sweep");
      continue;
    }
    columns.push_back(std::move(column));
    names.push_back(t.name);
  }
  Eigen::VectorXd b(static_cast<long>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) b(static_cast<long>(i)) = std::log(points[i].theta_num_rad);
  Fit fit = Solve(columns, names, b, solver);
  fit.dropped = dropped;
  FillResiduals(fit, points);
  return fit;
}

double Predict(const Fit& fit, const FitPoint& p) {
  if (fit.names.size() == 1 && fit.names[0] == "c") return fit.values[0] * p.theta_an_rad;
  double log_theta = 0;
  for (std::size_t j = 0; j < fit.names.size(); ++j) {
    const std::string& n = fit.names[j];
    const double x = n == "log_C" ? 1.0 : n == "alpha_m" ? std::log(p.m_kg)
                   : n == "beta_k" ? std::log(p.k_N_per_m) : n == "gamma_h_d" ? std::log(p.h_d_m)
                   : n == "epsilon_km" ? std::log(p.km_Nm_per_A) : n == "zeta_ge" ? std::log(p.ge_rad_per_m)
                   : n == "eta_r" ? std::log(p.r_ohm) : std::log(p.L_m);
    log_theta += fit.values[j] * x;
  }
  return std::exp(log_theta);
}

}  // namespace hopsweep::analysis
