#include "core/model/gait_solver.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/model/enum_names.h"
#include "core/model/flight.h"

namespace hopsweep::model {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr int kMaxNewtonIterations = 8;
// Bracket growth from the guess: x_dot0 is multiplied (or divided) by this until the residual
// changes sign, at most kMaxBracketSteps times (1.25^40 ~ 7500: any sane guess is covered).
constexpr double kBracketGrowth = 1.25;
constexpr int kMaxBracketSteps = 40;
constexpr std::uintmax_t kMaxBracketIterations = 100;

struct Evaluation {
  bool reached_mid = false;  // l_dot = 0 was reached: residual is theta(t_mid).
  bool fell = false;         // the stance fell over or collapsed first.
  bool failed = false;       // integrator error or no event before the stop time.
  double x = 0.0;
  double residual = 0.0;     // theta(t_mid), or -+pi/2 as a sign-carrying stand-in for a fall.
  double derivative = 0.0;   // d theta(t_mid) / d x_dot0 (with sensitivities only)
  StanceStart start{};
  StanceTrace trace;
};

// Evaluates theta(t_mid)(x_dot0), keeps the solver's counters and the best evaluation so far.
class Residual {
 public:
  Residual(const HopperParams& params, const GaitParams& gait, StanceIntegrator& integrator,
           GaitSolution& solution)
      : params_(params),
        gait_(gait),
        integrator_(integrator),
        constants_(MakeStanceConstants(params)),
        solution_(solution) {}

  Evaluation Evaluate(double x, bool with_sensitivity) {
    Evaluation e;
    e.x = x;
    e.start = MakeStanceStart(params_.robot, gait_, x);
    e.trace = integrator_.Integrate(
        constants_, e.start, StanceStop::kMidStance,
        with_sensitivity ? StanceVariations::kApexSpeed : StanceVariations::kNone,
        params_.solver.rtol);
    ++solution_.integrations;
    solution_.steps += e.trace.steps;
    solution_.rhs_evals += e.trace.rhs_evals;
    switch (e.trace.outcome) {
      case StanceOutcome::kReachedStop: {
        e.reached_mid = true;
        const StanceState& s = e.trace.mid;
        e.residual = s[kAngle];
        if (with_sensitivity) {
          // t_mid moves with x_dot0: l_dot(t_mid) = 0 gives dt_mid/dx = -S_ldot / l_ddot.
          const double l_ddot =
              ComputeAccelerations(constants_, s[kLength], s[kAngle], s[kLengthRate],
                                   s[kAngleRate]).length_m_per_s2;
          e.derivative = s[kSensAngle] - s[kAngleRate] * s[kSensLengthRate] / l_ddot;
        }
        break;
      }
      case StanceOutcome::kFellForward:
        e.fell = true;
        e.residual = kHalfPi;
        break;
      case StanceOutcome::kFellBackward:
      case StanceOutcome::kCollapsed:
        e.fell = true;
        e.residual = -kHalfPi;
        break;
      case StanceOutcome::kTimedOut:
      case StanceOutcome::kIntegratorError:
        e.failed = true;
        break;
    }
    if (e.reached_mid && (!best_ || std::abs(e.residual) < std::abs(best_->residual))) best_ = e;
    return e;
  }

  // Makes e moved by `step` along its sensitivities the solution (see RunNewton).
  void AcceptLinearised(const Evaluation& e, double step, double predicted_residual) {
    Evaluation moved = e;
    StanceState& s = moved.trace.mid;
    const double l_ddot = ComputeAccelerations(constants_, s[kLength], s[kAngle], s[kLengthRate],
                                               s[kAngleRate]).length_m_per_s2;
    // l_dot = 0 at mid-stance, so l and the work integral do not move with t_mid to first order.
    moved.x = e.x + step;
    moved.start = MakeStanceStart(params_.robot, gait_, moved.x);
    moved.trace.mid_time_s += -s[kSensLengthRate] / l_ddot * step;
    s[kLength] += s[kSensLength] * step;
    s[kWork] += s[kSensWork] * step;
    s[kAngle] = predicted_residual;
    moved.trace.peak_length_rate_m_per_s += moved.trace.peak_length_rate_sensitivity * step;
    moved.residual = predicted_residual;
    best_ = moved;
  }

  const std::optional<Evaluation>& best() const { return best_; }
  bool converged() const {
    return best_ && std::abs(best_->residual) <= params_.solver.gait_tol_rad;
  }

 private:
  const HopperParams& params_;
  const GaitParams& gait_;
  StanceIntegrator& integrator_;
  StanceConstants constants_;
  GaitSolution& solution_;
  std::optional<Evaluation> best_;
};

std::string Describe(const Evaluation& e) {
  return e.trace.outcome == StanceOutcome::kTimedOut
             ? "no mid-stance before the stop time"
             : "integrator error flag " + std::to_string(e.trace.error_flag);
}

// Safeguarded Newton from the guess. Returns false when it should hand over to bracketing.
//
// The last Newton step is applied without another integration when the quadratic model says it
// lands within tolerance: with r'' the residual's curvature, the residual at x + step is about
// r'' step^2 / 2, and every output moves by its sensitivity times step with an error of the
// same (second) order. r'' comes from the last two derivatives; before the second integration
// only from a neighbour's (GaitGuess), taken kCarriedCurvatureSafety times over. A warm start
// close enough (warm_start.h) then ends the solve after a single integration.
bool RunNewton(Residual& residual, const GaitGuess& guess, const SolverOptions& options,
               GaitSolution& solution) {
  double x = guess.apex_speed_m_per_s;
  std::optional<Evaluation> previous;
  for (int i = 0; i < kMaxNewtonIterations; ++i) {
    ++solution.iterations;
    const Evaluation e = residual.Evaluate(x, /*with_sensitivity=*/true);
    if (e.failed || !e.reached_mid) return false;
    std::optional<double> curvature;
    if (previous) {
      curvature = std::abs(e.derivative - previous->derivative) / std::abs(e.x - previous->x);
      solution.measured_curvature = *curvature;  // for the next warm start, even if done now
    } else if (guess.curvature_rad_s2_per_m2 > 0.0) {
      curvature = kCarriedCurvatureSafety * guess.curvature_rad_s2_per_m2;
    }
    if (residual.converged()) return true;
    const double step = -e.residual / e.derivative;
    if (!std::isfinite(step)) return false;
    if (curvature && std::abs(step) < 0.5 * x) {
      const double predicted = 0.5 * *curvature * step * step;
      if (predicted <= options.gait_tol_rad) {
        residual.AcceptLinearised(e, step, predicted);
        return true;
      }
    }
    previous = e;
    x += std::clamp(step, -0.5 * x, 0.5 * x);  // never more than halve or 1.5x per step
  }
  return false;
}

// Grows a bracket from `start` until theta(t_mid) changes sign, then TOMS 748 inside it.
void RunBracketing(Residual& residual, double start, GaitSolution& solution, bool& fell_nearby,
                   bool& bracketed, std::optional<Evaluation>& failure) {
  Evaluation a = residual.Evaluate(start, false);
  if (a.failed) { failure = a; return; }
  if (a.residual == 0.0 || residual.converged()) { bracketed = true; return; }
  const double factor = a.residual < 0.0 ? kBracketGrowth : 1.0 / kBracketGrowth;
  Evaluation b = a;
  for (int n = 0; n < kMaxBracketSteps; ++n) {
    b = residual.Evaluate(a.x * factor, false);
    if (b.failed) { failure = b; return; }
    if ((b.residual > 0.0) != (a.residual > 0.0)) break;
    a = b;
  }
  if ((b.residual > 0.0) == (a.residual > 0.0)) return;  // never changed sign
  bracketed = true;
  bool failed_inside = false;
  auto f = [&](double x) {
    ++solution.iterations;
    const Evaluation e = residual.Evaluate(x, false);
    if (e.failed) {
      failed_inside = true;
      failure = e;
    }
    if (e.fell) fell_nearby = true;
    return e.failed ? 0.0 : e.residual;  // 0 stops the search; failure is reported
  };
  auto stop = [&](double lo, double hi) {
    return failed_inside || residual.converged() ||
           std::abs(hi - lo) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(lo);
  };
  std::uintmax_t max_iterations = kMaxBracketIterations;
  double lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
  double f_lo = a.x < b.x ? a.residual : b.residual;
  double f_hi = a.x < b.x ? b.residual : a.residual;
  if (a.fell || b.fell) fell_nearby = true;
  boost::math::tools::toms748_solve(f, lo, hi, f_lo, f_hi, stop, max_iterations);
}

}  // namespace

GaitSolution SolvePassiveGait(const HopperParams& params, const GaitParams& gait,
                              StanceIntegrator& integrator, std::optional<GaitGuess> warm) {
  GaitSolution solution;
  Residual residual(params, gait, integrator, solution);
  const GaitGuess guess = warm.value_or(GaitGuess(LinearTheoryApexSpeed(params.robot, gait)));

  bool done = params.solver.method == GaitMethod::kNewton &&
              RunNewton(residual, guess, params.solver, solution);
  bool fell_nearby = false;
  bool bracketed = false;
  std::optional<Evaluation> failure;
  if (!done) {
    solution.used_fallback = params.solver.method == GaitMethod::kNewton;
    const double start = residual.best() ? residual.best()->x : guess.apex_speed_m_per_s;
    RunBracketing(residual, start, solution, fell_nearby, bracketed, failure);
  }

  if (failure) {
    solution.status = GaitStatus::kIntegratorFailed;
    solution.message = Describe(*failure) + " at x_dot0 = " + std::to_string(failure->x);
    return solution;
  }
  const std::optional<Evaluation>& best = residual.best();
  if (best) {
    solution.apex_speed_m_per_s = best->x;
    solution.residual_rad = best->residual;
    solution.start = best->start;
    solution.half_stance = best->trace;
  }
  const double bound = std::max(params.solver.gait_tol_rad,
                                kResidualFloorFactor * params.solver.rtol);
  if (best && std::abs(best->residual) <= bound) {
    solution.status = GaitStatus::kOk;
    return solution;
  }
  if (!best) {
    solution.status = GaitStatus::kNoPeriodicGait;
    solution.message = "no x_dot0 tried reaches mid-stance: the stance collapses or falls over "
                       "for every apex speed";
  } else if (fell_nearby) {
    solution.status = GaitStatus::kFalls;
    solution.message = "the symmetric stance sits on the edge of falling: x_dot0 just past it "
                       "falls over or collapses before mid-stance";
  } else {
    solution.status = GaitStatus::kNoPeriodicGait;
    solution.message = bracketed ? "theta(t_mid) jumps across zero: no symmetric stance"
                                 : "theta(t_mid) never changes sign: no symmetric stance";
  }
  return solution;
}

namespace {

constexpr EnumNames<GaitStatus, 4> kGaitStatuses = {{{GaitStatus::kOk, "ok"},
                                                     {GaitStatus::kNoPeriodicGait, "no_periodic_gait"},
                                                     {GaitStatus::kFalls, "falls"},
                                                     {GaitStatus::kIntegratorFailed, "integrator_failed"}}};

}  // namespace

std::string_view Name(GaitStatus status) { return NameIn(kGaitStatuses, status); }

}  // namespace hopsweep::model
