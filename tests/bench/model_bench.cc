// Science-core benchmarks (issue 2 §5; the apex eigenvalue's cost, issue 14, as the Stability_*
// variants). One core: run with `taskset -c 0`.
//   build/tests/bench/model_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/tests/bench/model_bench --benchmark_filter=Stability
//     --benchmark_enable_random_interleaving=true --benchmark_repetitions=20  (one line)
// Counters per sample: integrations (half-stance integrations) and rhs (right-hand-side
// evaluations), so the time per sample can be split into integrations x cost per integration.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/model/flight.h"
#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/model/warm_start.h"

namespace hopsweep::model {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Stability off unless a benchmark asks for it: the figures before issue 14 are without it.
HopperParams Params(ModelKind kind, IntegratorKind integrator, double rtol,
                    GaitMethod method = GaitMethod::kNewton, bool stability = false) {
  HopperParams params;
  params.model.kind = kind;
  params.solver.integrator = integrator;
  params.solver.rtol = rtol;
  params.solver.method = method;
  params.solver.stability = stability;
  return params;
}

void Report(benchmark::State& state, long samples, long integrations, long rhs) {
  state.counters["integrations"] =
      benchmark::Counter(static_cast<double>(integrations) / static_cast<double>(samples));
  state.counters["rhs"] =
      benchmark::Counter(static_cast<double>(rhs) / static_cast<double>(samples));
  state.counters["per_sample_us"] = benchmark::Counter(
      static_cast<double>(samples), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["per_sample_us"] = benchmark::Counter(
      static_cast<double>(samples) * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One cold sample: gait solve from the linear-theory guess, then the energy bill.
void ColdSample(benchmark::State& state, ModelKind kind, IntegratorKind integrator, double rtol,
                GaitMethod method, bool stability = false) {
  const HopperParams params = Params(kind, integrator, rtol, method, stability);
  const GaitParams gait{0.57, 15 * kDeg};
  Workspace workspace;
  long samples = 0, integrations = 0, rhs = 0;
  for (auto _ : state) {
    const Sample s = ComputeSample(params, gait, workspace);
    benchmark::DoNotOptimize(s.energy_per_metre_J_per_m);
    ++samples;
    integrations += s.stats.integrations;
    rhs += s.stats.rhs_evals + s.stats.stability_rhs_evals;
  }
  Report(state, samples, integrations, rhs);
}

// A theta0 line of a sweep job (5..30 deg in 0.5 deg steps), each solve warm-started from its
// neighbours, the stability passes kEnsembleMembers at a time as the worker's job runner does.
void WarmLine(benchmark::State& state, ModelKind kind, IntegratorKind integrator, double rtol,
              bool stability = false) {
  const HopperParams params = Params(kind, integrator, rtol, GaitMethod::kNewton, stability);
  Workspace workspace;
  long samples = 0, integrations = 0, rhs = 0;
  std::vector<Sample> pending;
  std::vector<GaitParams> gaits;
  auto flush = [&] {
    FillStabilities(params, gaits, pending, workspace);
    for (const Sample& s : pending) {
      ++samples;
      integrations += s.stats.integrations;
      rhs += s.stats.rhs_evals + s.stats.stability_rhs_evals;
    }
    pending.clear();
    gaits.clear();
  };
  for (auto _ : state) {
    WarmStart warm;
    for (double theta = 5.0; theta <= 30.0 + 1e-9; theta += 0.5) {
      const GaitParams gait{0.57, theta * kDeg};
      pending.push_back(ComputeSample(params, gait, workspace, warm.Guess(theta * kDeg),
                                      StabilityTiming::kDeferred));
      gaits.push_back(gait);
      const Sample& s = pending.back();
      warm.Remember(theta * kDeg, s.apex_speed_m_per_s, s.stats.measured_curvature);
      if (pending.size() == kEnsembleMembers) flush();
    }
    flush();
  }
  Report(state, samples, integrations, rhs);
}

// One half-stance integration, the unit everything else is counted in.
void HalfStance(benchmark::State& state, IntegratorKind integrator, double rtol) {
  const HopperParams params = Params(ModelKind::kSlip, integrator, rtol);
  const GaitParams gait{0.57, 15 * kDeg};
  Workspace workspace;
  StanceIntegrator& stance = workspace.Integrator(integrator);
  const StanceConstants constants = MakeStanceConstants(params);
  const StanceStart start = MakeStanceStart(params.robot, gait, 2.84);
  long rhs = 0, n = 0;
  for (auto _ : state) {
    const StanceTrace t =
        stance.Integrate(constants, start, StanceStop::kMidStance, StanceVariations::kNone, rtol);
    benchmark::DoNotOptimize(t.mid);
    rhs += t.rhs_evals;
    ++n;
  }
  Report(state, n, n, rhs);
}

// One cell optimum to 0.01 deg: scan + Brent, warm-started along the line.
void CellOptimum(benchmark::State& state, ModelKind kind, IntegratorKind integrator, double rtol,
                 bool stability = false) {
  const HopperParams params = Params(kind, integrator, rtol, GaitMethod::kNewton, stability);
  Workspace workspace;
  long samples = 0;
  for (auto _ : state) {
    const OptimumResult r = FindOptimum(params, 0.57, workspace);
    benchmark::DoNotOptimize(r.theta0_opt_rad);
    samples += r.samples;
  }
  state.counters["samples"] = benchmark::Counter(static_cast<double>(samples),
                                                 benchmark::Counter::kAvgIterations);
}

constexpr auto kCvode = IntegratorKind::kCvodeAdams;
constexpr auto kArkode = IntegratorKind::kArkodeErk;
constexpr auto kSlip = ModelKind::kSlip;
constexpr auto kFull = ModelKind::kFull;
constexpr auto kNewton = GaitMethod::kNewton;
constexpr auto kBracket = GaitMethod::kBracketing;

BENCHMARK_CAPTURE(HalfStance, cvode_1e9, kCvode, 1e-9)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(HalfStance, arkode_1e9, kArkode, 1e-9)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(HalfStance, cvode_1e12, kCvode, 1e-12)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(HalfStance, arkode_1e12, kArkode, 1e-12)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(ColdSample, slip_cvode_1e9_newton, kSlip, kCvode, 1e-9, kNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, slip_arkode_1e9_newton, kSlip, kArkode, 1e-9, kNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, slip_arkode_1e9_toms748, kSlip, kArkode, 1e-9, kBracket)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, slip_cvode_1e12_newton, kSlip, kCvode, 1e-12, kNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, slip_arkode_1e12_newton, kSlip, kArkode, 1e-12, kNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, full_arkode_1e9_newton, kFull, kArkode, 1e-9, kNewton)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, full_arkode_1e12_newton, kFull, kArkode, 1e-12, kNewton)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(WarmLine, slip_cvode_1e9, kSlip, kCvode, 1e-9)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(WarmLine, slip_arkode_1e9, kSlip, kArkode, 1e-9)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(WarmLine, full_arkode_1e9, kFull, kArkode, 1e-9)->Unit(benchmark::kMillisecond);

// Issue 14: the apex eigenvalue's cost, each variant beside its baseline (run these with
// --benchmark_filter=Stability --benchmark_enable_random_interleaving=true).
BENCHMARK_CAPTURE(ColdSample, Stability_slip_off, kSlip, kArkode, 1e-10, kNewton, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, Stability_slip_on, kSlip, kArkode, 1e-10, kNewton, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, Stability_full_off, kFull, kArkode, 1e-10, kNewton, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ColdSample, Stability_full_on, kFull, kArkode, 1e-10, kNewton, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WarmLine, Stability_slip_off, kSlip, kArkode, 1e-10, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(WarmLine, Stability_slip_on, kSlip, kArkode, 1e-10, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(WarmLine, Stability_full_off, kFull, kArkode, 1e-10, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(WarmLine, Stability_full_on, kFull, kArkode, 1e-10, true)->Unit(benchmark::kMillisecond);
// The cell: scan + Brent (off), plus lambda on every sample and the boundary search (on).
BENCHMARK_CAPTURE(CellOptimum, Stability_full_off, kFull, kArkode, 1e-10, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CellOptimum, Stability_full_on, kFull, kArkode, 1e-10, true)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(CellOptimum, slip_arkode_1e10, kSlip, kArkode, 1e-10)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(CellOptimum, full_arkode_1e10, kFull, kArkode, 1e-10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hopsweep::model

BENCHMARK_MAIN();
