// Issue 14's numbers: docs/validation.md §8 and §9 are this program's output.
//   build/tests/bench/stability_report paper        the paper's robots: stable or not, the
//                                                   boundary, the premium
//   build/tests/bench/stability_report seyfarth     Seyfarth et al. 2002's spring-mass runner
//   build/tests/bench/stability_report convergence  lambda's error against rtol
//   build/tests/bench/stability_report checks       eigenvalue 1, references, energy
//   build/tests/bench/stability_report cost on|off [cold]   a fixed workload for
//                                                   valgrind --tool=callgrind (docs/benchmarks.md)

#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

#include "core/model/apex_map.h"
#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/model/sample_fields.h"
#include "core/model/warm_start.h"

namespace hopsweep::model {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Robot {
  const char* name;
  double m, k, h;
};

void PrintCell(const Robot& robot, ModelKind kind) {
  HopperParams params;
  params.model.kind = kind;
  params.robot.mass_kg = robot.m;
  params.robot.stiffness_N_per_m = robot.k;
  Workspace workspace;
  const OptimumResult r = FindOptimum(params, robot.h, workspace);
  std::printf("| %s | %g | %g | %.2f | %s | %.2f | %.4f | %.4f | %s |", robot.name, robot.m,
              robot.k, robot.h, Name(kind).data(), r.theta0_opt_rad / kDeg,
              r.at_optimum.energy_per_metre_J_per_m, r.at_optimum.apex_eigenvalue,
              r.at_optimum.self_stable ? "yes" : "no");
  if (!r.stable) {
    std::printf(" — | — | — | — |\n");
    return;
  }
  const StableOptimum& s = *r.stable;
  std::printf(" ");
  // An interval ending on the scan's last angle is open there: the scan stops, not stability.
  for (std::size_t i = 0; i < s.intervals.size(); ++i) {
    std::printf("%s%.4f–", i ? ", " : "", s.intervals[i].from_rad / kDeg);
    if (s.intervals[i].to_rad == s.scan_to_rad) {
      std::printf("%.0f (scan end)", s.scan_to_rad / kDeg);
    } else {
      std::printf("%.4f", s.intervals[i].to_rad / kDeg);
    }
  }
  if (s.theta0_opt_stable_rad) {
    std::printf(" | %.4f | %.4f | %+.2f %% |\n", *s.theta0_opt_stable_rad / kDeg,
                *s.ehat_opt_stable_J_per_m, *s.stable_premium_pct);
  } else {
    std::printf(" | — | — | — |\n");
  }
}

void Paper() {
  const Robot robots[] = {{"Fig. 3", 10, 10000, 0.57},  {"Fig. 3", 10, 10000, 0.70},
                          {"Table 1", 5, 4000, 0.70},   {"Table 1", 5, 20000, 0.70},
                          {"Table 1", 20, 10000, 0.70}, {"Table 1", 20, 20000, 0.70},
                          {"Table 1", 30, 15000, 0.70}, {"Table 1", 30, 20000, 0.70}};
  std::printf(
      "| robot | m (kg) | k (N/m) | h (m) | model | θ0,opt (°) | ê_min (J/m) | λ at θ0,opt | "
      "self-stable | stable θ0 (°) | θ0,opt,stable (°) | ê there (J/m) | premium |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Robot& robot : robots) {
    for (ModelKind kind : {ModelKind::kSlip, ModelKind::kFull}) PrintCell(robot, kind);
  }
}

// The passive gaits at a fixed energy g h + x_dot0^2 / 2 = e (per unit mass): the roots in h of
// that equation along x_dot0(h, theta0), bracketed on a grid and refined by TOMS 748; a pair
// closer than the grid step (near the fold where they are born) by Brent's minimum between.
std::vector<double> GaitsAtEnergy(const HopperParams& params, double theta0, double e,
                                  Workspace& workspace) {
  HopperParams scan = params;
  scan.solver.stability = false;
  const double g = params.robot.gravity_m_per_s2;
  const double lo = params.robot.leg_length_m * std::cos(theta0) + 1e-4;
  const double hi = e / g;
  WarmStart warm;  // keyed by h along this grid
  auto excess = [&](double h) -> std::optional<double> {
    const Sample s = ComputeSample(scan, GaitParams{h, theta0}, workspace, warm.Guess(h));
    if (!HasGait(s)) return std::nullopt;
    warm.Remember(h, s.apex_speed_m_per_s, s.stats.measured_curvature);
    return g * h + 0.5 * s.apex_speed_m_per_s * s.apex_speed_m_per_s - e;
  };
  constexpr int kGrid = 120;
  std::vector<double> hs;
  std::vector<std::optional<double>> fs;
  for (int i = 0; i < kGrid; ++i) {
    hs.push_back(lo + (hi - lo) * i / kGrid);
    fs.push_back(excess(hs.back()));
  }
  std::vector<double> roots;
  auto refine = [&](double a, double b, double fa, double fb) {
    std::uintmax_t iterations = 100;
    auto fn = [&](double x) { return excess(x).value_or(1.0); };
    const auto bracket = boost::math::tools::toms748_solve(
        fn, a, b, fa, fb, [](double x, double y) { return std::abs(y - x) < 1e-10; }, iterations);
    roots.push_back(0.5 * (bracket.first + bracket.second));
  };
  for (int i = 1; i < kGrid; ++i) {
    if (!fs[i] || !fs[i - 1]) continue;
    if ((*fs[i] > 0) != (*fs[i - 1] > 0)) refine(hs[i - 1], hs[i], *fs[i - 1], *fs[i]);
    // Near the fold the two fixed points are closer than the grid: a positive local minimum of
    // the excess may hide a negative dip between them.
    if (i + 1 < kGrid && fs[i + 1] && *fs[i] > 0 && *fs[i] <= *fs[i - 1] && *fs[i] <= *fs[i + 1]) {
      std::uintmax_t iterations = 200;
      const auto [h_min, f_min] = boost::math::tools::brent_find_minima(
          [&](double x) { return excess(x).value_or(1e9); }, hs[i - 1], hs[i + 1], 40, iterations);
      if (f_min < 0) {
        refine(hs[i - 1], h_min, *fs[i - 1], f_min);
        refine(h_min, hs[i + 1], f_min, *fs[i + 1]);
      }
    }
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

// The self-stable fixed point at (alpha0, energy), if any (the lowest-lambda one).
std::optional<Sample> StableGaitAtEnergy(const HopperParams& params, double alpha_deg, double e,
                                         Workspace& workspace, double* height = nullptr) {
  const double theta0 = (90.0 - alpha_deg) * kDeg;
  for (double h : GaitsAtEnergy(params, theta0, e, workspace)) {
    Sample s = ComputeSample(params, GaitParams{h, theta0}, workspace);
    if (s.self_stable) {
      if (height) *height = h;
      return s;
    }
  }
  return std::nullopt;
}

// Hops of the nonlinear map from (y0, x_dot from the energy) until the apex height is within
// 1 cm of y_star; -1 if it falls or does not converge in 100 hops.
int HopsToConverge(const HopperParams& params, double theta0, double e, double y0, double y_star,
                   Workspace& workspace) {
  const double g = params.robot.gravity_m_per_s2;
  ApexState apex{y0, std::sqrt(2 * (e - g * y0))};
  for (int n = 0; n < 100; ++n) {
    if (std::abs(apex.height_m - y_star) < 0.01) return n;
    const std::optional<ApexState> next =
        ApexToApex(params, theta0, apex, workspace.Integrator(params.solver.integrator));
    if (!next) return -1;
    apex = *next;
  }
  return -1;
}

// The angles of attack alpha0 = 90 deg - theta0 with a self-stable fixed point at the energy of
// speed v at apex height 1 m: a 0.5 deg scan over 55..80 deg, each end refined by bisection to
// 0.01 deg (assuming one band, as found).
void SeyfarthRow(HopperParams params, double v, double k, Workspace& workspace) {
  params.robot.stiffness_N_per_m = k;
  const double e = params.robot.gravity_m_per_s2 * 1.0 + 0.5 * v * v;
  std::optional<double> first, last;
  for (double alpha = 55.0; alpha <= 80.0 + 1e-9; alpha += 0.5) {
    if (!StableGaitAtEnergy(params, alpha, e, workspace)) continue;
    if (!first) first = alpha;
    last = alpha;
  }
  if (!first) {
    std::printf("| %.1f | %.0f | none in 55–80° | | |\n", v, k / 1000);
    return;
  }
  auto refine = [&](double stable, double unstable) {
    while (std::abs(stable - unstable) > 0.01) {
      const double mid = 0.5 * (stable + unstable);
      (StableGaitAtEnergy(params, mid, e, workspace) ? stable : unstable) = mid;
    }
    return stable;
  };
  const double from = *first > 55.0 ? refine(*first, *first - 0.5) : *first;
  const double to = *last < 80.0 ? refine(*last, *last + 0.5) : *last;
  double y_from = 0, y_to = 0;
  const Sample a = *StableGaitAtEnergy(params, from, e, workspace, &y_from);
  const Sample b = *StableGaitAtEnergy(params, to, e, workspace, &y_to);
  std::printf("| %.1f | %.0f | %.2f–%.2f | %+.3f / %+.3f | %.3f / %.3f |\n", v, k / 1000, from, to,
              a.apex_eigenvalue, b.apex_eigenvalue, y_from, y_to);
}

void Seyfarth() {
  HopperParams params;
  params.model.kind = ModelKind::kSlip;
  params.robot.mass_kg = 80;
  params.robot.leg_length_m = 1.0;
  Workspace workspace;
  std::printf("Spring-mass runner, m = 80 kg, L0 = 1 m, energy of speed v at apex height 1 m\n");
  std::printf(
      "| v (m/s) | k (kN/m) | α0 with a stable fixed point (°) | λ at the ends | y* at "
      "the ends (m) |\n|---|---|---|---|---|\n");
  for (double k : {10000.0, 15000.0, 20000.0, 25000.0, 30000.0, 40000.0}) {
    SeyfarthRow(params, 5.0, k, workspace);
  }
  for (double v : {3.0, 3.5, 4.0, 4.5, 6.0, 7.0}) SeyfarthRow(params, v, 20000.0, workspace);

  params.robot.stiffness_N_per_m = 20000;
  const double e = params.robot.gravity_m_per_s2 + 12.5;
  const double theta0 = 22 * kDeg;  // alpha0 = 68 deg
  for (double h : GaitsAtEnergy(params, theta0, e, workspace)) {
    const Sample s = ComputeSample(params, GaitParams{h, theta0}, workspace);
    std::printf(
        "alpha0 = 68 deg, k = 20 kN/m, v = 5 m/s: fixed point y* = %.4f m, x_dot* = %.4f "
        "m/s, lambda = %+.6f; hops from y0 = 1.25 m to within 1 cm: %d\n",
        h, s.apex_speed_m_per_s, s.apex_eigenvalue,
        HopsToConverge(params, theta0, e, 1.25, h, workspace));
  }
}

void Convergence() {
  std::printf(
      "| integrator | model | stability rtol | max |Δλ| over θ0 = 2..60°, h = 0.57, 0.70 | "
      "mean steps |\n|---|---|---|---|---|\n");
  for (IntegratorKind integrator : {IntegratorKind::kArkodeErk, IntegratorKind::kCvodeAdams}) {
    for (ModelKind kind : {ModelKind::kSlip, ModelKind::kFull}) {
      HopperParams params;
      params.model.kind = kind;
      params.solver.integrator = integrator;
      Workspace workspace;
      const double rtols[] = {1e-11, 1e-10, 1e-9, 1e-8, 1e-7};
      double worst[5] = {}, steps[5] = {};
      int n = 0;
      for (double h : {0.57, 0.70}) {
        for (double theta = 2; theta <= 60; theta += 2) {
          HopperParams reference = params;
          reference.solver.rtol = 1e-14;  // the stability integration at 1e-12 / 1e-13
          const Sample s = ComputeSample(reference, GaitParams{h, theta * kDeg}, workspace);
          if (s.stability != StabilityStatus::kOk) continue;
          ++n;
          for (int i = 0; i < 5; ++i) {
            const ApexStability a =
                ComputeApexStability(params, GaitParams{h, theta * kDeg}, s.apex_speed_m_per_s,
                                     StabilityStopTime(params.solver, 0.5 * s.stance_time_s),
                                     workspace.Integrator(integrator),
                                     rtols[i]);
            worst[i] = std::max(worst[i], std::abs(a.eigenvalue - s.apex_eigenvalue));
            steps[i] += static_cast<double>(a.steps);
          }
        }
      }
      for (int i = 0; i < 5; ++i) {
        std::printf("| %s | %s | %.0e | %.1e | %.1f |\n", Name(integrator).data(),
                    Name(kind).data(), rtols[i], worst[i], steps[i] / n);
      }
    }
  }
}

// The consistency checks of docs/validation.md §8, as maxima over theta0 = 2..60 deg at
// h = 0.57 and 0.70 m (the unit tests hold the same at a few points).
void Checks() {
  std::printf(
      "| model | max \\|eigenvalue nearest 1 − 1\\| | max \\|λ − λ_whole\\| | max \\|λ − λ_FD\\| | "
      "max \\|(g, ẋ)J − (g, ẋ)\\| (relative; conserved by the SLIP only) "
      "|\n|---|---|---|---|---|\n");
  for (ModelKind kind : {ModelKind::kSlip, ModelKind::kFull}) {
    HopperParams params;
    params.model.kind = kind;
    HopperParams fine = params;
    fine.solver.rtol = 1e-12;
    Workspace workspace;
    StanceIntegrator& integrator = workspace.Integrator(params.solver.integrator);
    double unit = 0, whole = 0, fd = 0, energy = 0;
    for (double h : {0.57, 0.70}) {
      for (double theta = 2; theta <= 60; theta += 2) {
        const GaitParams gait{h, theta * kDeg};
        const Sample s = ComputeSample(params, gait, workspace);
        if (s.stability != StabilityStatus::kOk) continue;
        const ApexJacobian& j = s.apex_jacobian;
        const double tr = Trace(j), det = Determinant(j);
        const double root = std::sqrt(std::max(0.0, tr * tr - 4 * det));
        unit =
            std::max(unit, std::min(std::abs((tr + root) / 2 - 1), std::abs((tr - root) / 2 - 1)));
        const auto w = WholeStanceApexJacobian(params, gait, s.apex_speed_m_per_s, integrator);
        if (w) whole = std::max(whole, std::abs(Trace(*w) - 1 - s.apex_eigenvalue));
        const auto f =
            FiniteDifferenceApexJacobian(fine, gait, s.apex_speed_m_per_s, 1e-4, 1e-4, integrator);
        if (f) fd = std::max(fd, std::abs(Trace(*f) - 1 - s.apex_eigenvalue));
        const double g = params.robot.gravity_m_per_s2, v = s.apex_speed_m_per_s;
        energy = std::max(energy, std::abs(g * j.dh_dh + v * j.dxdot_dh - g) / g);
        energy = std::max(energy, std::abs(g * j.dh_dxdot + v * j.dxdot_dxdot - v) / v);
      }
    }
    std::printf("| %s | %.1e | %.1e | %.1e | %.1e |\n", Name(kind).data(), unit, whole, fd, energy);
  }
}

// The finite-difference reference against its step, at one gait (full model, h = 0.57 m,
// theta0 = 25 deg): truncation ~ step^2 on one side, integration noise ~ rtol / step on the other.
void FiniteDifferenceSteps() {
  HopperParams params;
  HopperParams fine = params;
  fine.solver.rtol = 1e-12;
  Workspace workspace;
  const GaitParams gait{0.57, 25 * kDeg};
  const Sample s = ComputeSample(params, gait, workspace);
  std::printf("| step (m, m/s) | λ_FD − λ |\n|---|---|\n");
  for (double step : {1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6}) {
    const auto f = FiniteDifferenceApexJacobian(fine, gait, s.apex_speed_m_per_s, step, step,
                                                workspace.Integrator(params.solver.integrator));
    std::printf("| %.0e | %+.1e |\n", step, f ? Trace(*f) - 1 - s.apex_eigenvalue : NAN);
  }
}

// Two theta0 lines per model (5..30 deg in 0.5 deg steps at h = 0.57 and 0.70 m), the shape of
// a sweep job, with the eigenvalue on or off; warm-started along the line as a sweep does, or
// cold (every sample from the linear-theory guess, as `hopsweep sample`).
void Cost(bool stability, bool warm_start) {
  double checksum = 0.0;
  long samples = 0, steps = 0, stability_steps = 0;
  for (ModelKind kind : {ModelKind::kSlip, ModelKind::kFull}) {
    HopperParams params;
    params.model.kind = kind;
    params.solver.stability = stability;
    Workspace workspace;
    for (double h : {0.57, 0.70}) {
      WarmStart warm;
      for (double theta = 5.0; theta <= 30.0 + 1e-9; theta += 0.5) {
        const std::optional<GaitGuess> guess =
            warm_start ? warm.Guess(theta * kDeg) : std::optional<GaitGuess>();
        const Sample s = ComputeSample(params, GaitParams{h, theta * kDeg}, workspace, guess);
        warm.Remember(theta * kDeg, s.apex_speed_m_per_s, s.stats.measured_curvature);
        checksum += s.energy_per_metre_J_per_m + s.apex_eigenvalue;
        ++samples;
        steps += s.stats.steps;
        stability_steps += s.stats.stability_steps;
      }
    }
  }
  std::printf("%ld samples, %ld gait steps, %ld stability steps, checksum %.12f\n", samples, steps,
              stability_steps, checksum);
}

}  // namespace
}  // namespace hopsweep::model

int main(int argc, char** argv) {
  using namespace hopsweep::model;
  const std::string_view mode = argc > 1 ? argv[1] : "paper";
  if (mode == "paper") {
    Paper();
  } else if (mode == "seyfarth") {
    Seyfarth();
  } else if (mode == "convergence") {
    Convergence();
  } else if (mode == "checks") {
    Checks();
    FiniteDifferenceSteps();
  } else if (mode == "cost" && argc > 2) {
    Cost(std::strcmp(argv[2], "on") == 0, !(argc > 3 && std::strcmp(argv[3], "cold") == 0));
  } else {
    std::fprintf(stderr,
                 "usage: stability_report paper|seyfarth|convergence|checks|cost on|off [cold]\n");
    return 2;
  }
  return 0;
}
