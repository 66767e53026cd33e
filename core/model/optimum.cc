#include "core/model/optimum.h"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/model/enum_names.h"
#include "core/model/stable_optimum.h"
#include "core/model/theta_line.h"

namespace hopsweep::model {
namespace {

// theta0 where `excess(sample)` (voltage above V_max) crosses zero between a feasible and an
// infeasible scan point; the feasible end of the final bracket is returned.
template <typename Excess>
std::optional<double> FindCrossing(ThetaLine& line, const std::vector<ScanPoint>& scan,
                                   Excess excess, double tol_rad) {
  for (std::size_t j = 1; j < scan.size(); ++j) {
    const ScanPoint& lo = scan[j - 1];
    const ScanPoint& hi = scan[j];
    if (!HasGait(lo.sample) || !HasGait(hi.sample)) continue;
    const double f_lo = excess(lo.sample);
    const double f_hi = excess(hi.sample);
    if (f_lo > 0.0 || f_hi <= 0.0) continue;
    auto f = [&](double theta) {
      const Sample s = line.At(theta);
      return HasGait(s) ? excess(s) : std::numeric_limits<double>::max();
    };
    std::uintmax_t iterations = 100;
    auto stop = [tol_rad](double a, double b) { return std::abs(b - a) <= tol_rad; };
    const auto bracket = boost::math::tools::toms748_solve(f, lo.theta0_rad, hi.theta0_rad, f_lo,
                                                           f_hi, stop, iterations);
    return bracket.first;
  }
  return std::nullopt;
}

}  // namespace

constexpr EnumNames<OptimumStatus, 3> kOptimumStatuses = {{{OptimumStatus::kOk, "ok"},
                                                           {OptimumStatus::kNoGait, "no_gait"},
                                                           {OptimumStatus::kMotorInfeasible, "motor_infeasible"}}};

std::string_view Name(OptimumStatus status) { return NameIn(kOptimumStatuses, status); }

std::optional<OptimumStatus> ParseOptimumStatus(std::string_view name) { return ParseIn(kOptimumStatuses, name); }

OptimumOptions AdaptiveOptimumOptions(double from_rad, double to_rad, double tol_rad,
                                      double scan_step_rad) {
  OptimumOptions o;
  // An adaptive sweep asks for the stable set explicitly (its samples are all stored, and a
  // coarse scan can step over a narrow stable band).
  o.stable_search = false;
  o.theta_min_rad = from_rad;
  o.theta_max_rad = to_rad;
  o.scan_step_rad = scan_step_rad;
  // Brent stops when the bracket is within ~2^(1-bits) * |theta| (Boost.Math): the bits that
  // make that tol_rad at the top of the range; at least 8, at most double precision.
  o.brent_bits = std::clamp(static_cast<int>(std::ceil(1.0 - std::log2(tol_rad / to_rad))), 8, 52);
  o.crossing_tol_rad = tol_rad / 10.0;
  o.touchdown_crossing = false;
  return o;
}

OptimumResult FindOptimum(const HopperParams& params, double apex_height_m, Workspace& workspace,
                          const OptimumOptions& options) {
  OptimumResult result;
  ThetaLine line(params, apex_height_m, workspace, options.on_sample);

  // Below acos(h/L) there is no flight phase; start a hair above it.
  const double ratio = apex_height_m / params.robot.leg_length_m;
  const double no_flight_rad = ratio < 1.0 ? std::acos(ratio) : 0.0;
  const double theta_lo = std::max(options.theta_min_rad, no_flight_rad + 1e-3);
  const double theta_hi = std::min(options.theta_max_rad, kMaxTouchdownAngleRad - 1e-9);

  std::vector<ScanPoint> scan;
  for (double theta = theta_lo; theta <= theta_hi + 1e-12; theta += options.scan_step_rad) {
    scan.push_back({theta, line.At(theta)});
  }
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!HasGait(scan[i].sample)) continue;
    if (!best || scan[i].sample.energy_per_metre_J_per_m <
                     scan[*best].sample.energy_per_metre_J_per_m) {
      best = i;
    }
  }
  if (!best) {
    result.status = OptimumStatus::kNoGait;
    result.message = "no theta0 in the scan has a passive gait";
    result.samples = line.count();
    return result;
  }
  result.minimum_on_scan_edge = *best == 0 || *best + 1 == scan.size();

  const double a = scan[*best > 0 ? *best - 1 : 0].theta0_rad;
  const double b = scan[std::min(*best + 1, scan.size() - 1)].theta0_rad;
  auto ehat = [&](double theta) {
    const Sample s = line.At(theta);
    return HasGait(s) ? s.energy_per_metre_J_per_m : std::numeric_limits<double>::max();
  };
  std::uintmax_t brent_iterations = 200;
  const auto [theta_unc, ehat_unc] =
      boost::math::tools::brent_find_minima(ehat, a, b, options.brent_bits, brent_iterations);
  result.theta0_unconstrained_rad = theta_unc;
  result.ehat_unconstrained_J_per_m = ehat_unc;
  result.theta0_opt_rad = theta_unc;

  if (params.motor.max_voltage_V) {
    const double v_max = *params.motor.max_voltage_V;
    result.theta0_crit_stance_rad = FindCrossing(
        line, scan, [v_max](const Sample& s) { return s.peak_voltage_V - v_max; },
        options.crossing_tol_rad);
    if (options.touchdown_crossing) {
      result.theta0_crit_touchdown_rad = FindCrossing(
          line, scan, [v_max](const Sample& s) { return s.touchdown_voltage_V - v_max; },
          options.crossing_tol_rad);
    }
    const Sample& first = scan[0].sample;
    if (HasGait(first) && !first.feasible_stance) {
      result.status = OptimumStatus::kMotorInfeasible;
      result.message = "the motor cannot compensate friction even at the smallest theta0";
      result.samples = line.count();
      return result;
    }
    if (result.theta0_crit_stance_rad && *result.theta0_crit_stance_rad < theta_unc) {
      result.theta0_opt_rad = *result.theta0_crit_stance_rad;
      result.motor_constraint_active = true;
    }
  }
  if (options.stable_search && SamplesCarryStability(params)) {
    // Above theta0,crit (whole stance) the motor cannot compensate the friction.
    const StableSearch search{theta_unc, result.theta0_crit_stance_rad, options.stability_tol_rad};
    result.stable = FindStableOptimum(line, scan, search);
  }
  result.at_optimum = line.At(result.theta0_opt_rad);  // last: adaptive sweeps mark it so
  result.status = OptimumStatus::kOk;
  if (result.stable) SetPremium(result.at_optimum.energy_per_metre_J_per_m, *result.stable);
  result.samples = line.count();
  return result;
}

}  // namespace hopsweep::model
