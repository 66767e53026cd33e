// Prints the model's outputs in hexadecimal floating point (%a), every bit, for the warm theta0
// lines of model_bench (SLIP and full, rtol 1e-10, lambda on, both integrators), a few cold
// samples and two cell optima with their stability boundaries. Two builds print the same text
// exactly when their numbers are bit-identical:
//   diff <(A/model_digest) <(B/model_digest)
// (docs/benchmarks.md: how each performance lever was checked to keep the numbers.)

#include <cstdio>

#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/model/warm_start.h"

namespace hopsweep::model {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

HopperParams Params(ModelKind kind, IntegratorKind integrator, bool stability) {
  HopperParams params;
  params.model.kind = kind;
  params.solver.integrator = integrator;
  params.solver.rtol = 1e-10;
  params.solver.stability = stability;
  return params;
}

void Print(const char* label, double theta_deg, const Sample& s) {
  std::printf("%s %.1f %d %a %a %a %a %a %ld %ld %ld\n", label, theta_deg,
              static_cast<int>(s.status), s.apex_speed_m_per_s, s.energy_per_metre_J_per_m,
              s.apex_eigenvalue, s.max_length_rate_m_per_s, s.stance_time_s, s.stats.steps,
              s.stats.rhs_evals, s.stats.stability_rhs_evals);
}

void Line(const char* label, ModelKind kind, IntegratorKind integrator) {
  const HopperParams params = Params(kind, integrator, true);
  Workspace workspace;
  WarmStart warm;
  for (double theta = 5.0; theta <= 30.0 + 1e-9; theta += 0.5) {
    const Sample s = ComputeSample(params, GaitParams{0.57, theta * kDeg}, workspace,
                                   warm.Guess(theta * kDeg));
    warm.Remember(theta * kDeg, s.apex_speed_m_per_s, s.stats.measured_curvature);
    Print(label, theta, s);
  }
}

void Cold(const char* label, ModelKind kind, IntegratorKind integrator) {
  const HopperParams params = Params(kind, integrator, true);
  Workspace workspace;
  for (double theta : {3.0, 12.0, 15.0, 27.0, 40.0}) {
    Print(label, theta, ComputeSample(params, GaitParams{0.57, theta * kDeg}, workspace));
  }
}

void Optimum(const char* label, ModelKind kind, IntegratorKind integrator) {
  const HopperParams params = Params(kind, integrator, true);
  Workspace workspace;
  const OptimumResult r = FindOptimum(params, 0.57, workspace);
  std::printf("%s optimum %d %a %a %d", label, static_cast<int>(r.status), r.theta0_opt_rad,
              r.at_optimum.energy_per_metre_J_per_m, r.samples);
  if (r.stable) {
    for (const StableInterval& i : r.stable->intervals) {
      std::printf(" [%a %a]", i.from_rad, i.to_rad);
    }
  }
  std::printf("\n");
}

}  // namespace
}  // namespace hopsweep::model

int main() {
  using namespace hopsweep::model;
  constexpr auto kArkode = IntegratorKind::kArkodeErk;
  constexpr auto kCvode = IntegratorKind::kCvodeAdams;
  Line("line-slip-arkode", ModelKind::kSlip, kArkode);
  Line("line-full-arkode", ModelKind::kFull, kArkode);
  Line("line-slip-cvode", ModelKind::kSlip, kCvode);
  Cold("cold-slip-arkode", ModelKind::kSlip, kArkode);
  Cold("cold-full-cvode", ModelKind::kFull, kCvode);
  Optimum("cell-full-arkode", ModelKind::kFull, kArkode);
  Optimum("cell-slip-cvode", ModelKind::kSlip, kCvode);
  return 0;
}
