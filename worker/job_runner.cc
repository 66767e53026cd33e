#include "worker/job_runner.h"

#include <chrono>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/model/validation_error.h"
#include "core/model/warm_start.h"

namespace hopsweep::worker {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// Appends one sample as a row: its outputs in SampleFields() order, those it has no value for
// (that need a gait it lacks, or were not computed) set to 0: they are stored as unknown, and 0
// packs to nothing.
void Record(std::uint32_t offset, double theta0_rad, const model::Sample& sample, double wall_time_us,
            protocol::SampleRole role, protocol::SampleColumns& out) {
  thread_local std::vector<double> values;
  values.clear();
  for (const model::SampleField& f : model::SampleFields()) values.push_back(f.get(sample));
  for (std::size_t f = 0; f < values.size(); ++f) {
    if (!model::FieldKnown(f, sample.status, values)) values[f] = 0.0;
  }
  out.Append(offset, theta0_rad, sample.status, role, static_cast<float>(wall_time_us), values, sample.message);
}

// A line's samples whose apex stability is still to come: filled kEnsembleMembers at a time,
// as one ODE system (model::FillStabilities), then recorded in the line's order. Flushed when
// full, when the line ends and at the job's end, so a job's batches are the same every time.
class PendingLine {
 public:
  void Add(const model::HopperParams& params, std::uint32_t offset, const model::GaitParams& gait,
           model::Sample sample, double wall_time_us) {
    if (samples_.empty()) params_ = params;
    offsets_.push_back(offset);
    gaits_.push_back(gait);
    samples_.push_back(std::move(sample));
    wall_us_.push_back(wall_time_us);
  }
  bool Full() const { return samples_.size() >= model::kEnsembleMembers; }

  // The passes' time is shared evenly among the samples they served.
  void Flush(model::Workspace& workspace, protocol::SampleColumns& out) {
    if (samples_.empty()) return;
    const auto start = Clock::now();
    model::FillStabilities(params_, gaits_, samples_, workspace);
    const double share = MicrosecondsSince(start) / static_cast<double>(samples_.size());
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      Record(offsets_[i], gaits_[i].touchdown_angle_rad, samples_[i], wall_us_[i] + share,
             protocol::SampleRole::kGridPoint, out);
    }
    offsets_.clear();
    gaits_.clear();
    samples_.clear();
    wall_us_.clear();
  }

 private:
  model::HopperParams params_;
  std::vector<std::uint32_t> offsets_;
  std::vector<model::GaitParams> gaits_;
  std::vector<model::Sample> samples_;
  std::vector<double> wall_us_;
};

// The row of the cell's point when its search found no optimum: its best sample with a gait, or
// its first sample.
std::size_t FallbackPoint(const protocol::SampleColumns& samples, std::size_t first) {
  const std::size_t ehat = model::SampleFieldIndex("ehat");
  auto has_gait = [&](std::size_t i) { return model::HasGait(samples.statuses[i]); };
  std::size_t best = first;
  for (std::size_t i = first; i < samples.size(); ++i) {
    if (has_gait(i) && (!has_gait(best) || samples.value(i, ehat) < samples.value(best, ehat))) best = i;
  }
  return best;
}

// One cell of an adaptive sweep: the search's every sample, its optimum marked, and its outcome.
void SearchCell(const spec::SweepSpec& spec, std::uint32_t offset, const spec::Point& point,
                model::Workspace& workspace, protocol::SampleColumns& samples,
                std::vector<protocol::SearchOutcome>& optima) {
  using model::kDegToRad;
  const spec::AdaptiveTheta0& o = *spec.optimize;
  const std::size_t first = samples.size();
  model::OptimumOptions options = model::AdaptiveOptimumOptions(
      o.from_deg * kDegToRad, o.to_deg * kDegToRad, o.tol_deg * kDegToRad, o.scan_step_deg * kDegToRad);
  options.stable_search = o.stable;  // its extra samples are evaluations like the others
  auto start = Clock::now();
  options.on_sample = [&](double theta0_rad, const model::Sample& sample) {
    Record(offset, theta0_rad, sample, MicrosecondsSince(start), protocol::SampleRole::kEvaluation, samples);
    start = Clock::now();
  };
  protocol::SearchOutcome outcome;
  outcome.offset = offset;
  try {
    model::Validate(point.params);
    model::ValidateApexHeight(point.params, point.gait.apex_height_m);
    const model::OptimumResult r = model::FindOptimum(point.params, point.gait.apex_height_m, workspace, options);
    outcome.status = r.status;
    outcome.theta0_opt_rad = r.theta0_opt_rad;
    outcome.theta0_unconstrained_rad = r.theta0_unconstrained_rad;
    outcome.theta0_crit_rad = r.theta0_crit_stance_rad;
    outcome.motor_constraint_active = r.motor_constraint_active;
    outcome.on_scan_edge = r.minimum_on_scan_edge;
    outcome.samples = static_cast<std::uint32_t>(r.samples);
    if (r.status == model::OptimumStatus::kOk && samples.size() > first) {
      samples.roles.back() = protocol::SampleRole::kOptimum;  // at_optimum is evaluated last
    }
  } catch (const model::ValidationError& e) {
    // Validated before dispatch; a cell that still fails is reported, not fatal. No made-up
    // sample is stored under a real point's key: the real sample at the range's start is.
    std::fprintf(stderr, "hopsweep-worker: search of cell %u failed: %s\n", offset, e.what());
    outcome.status = model::OptimumStatus::kNoGait;
  }
  if (samples.size() == first) {
    // The range holds no angle with flight, so the search took no sample: the cell's point
    // records the real (failed) sample at the range's start.
    const auto begin = Clock::now();
    model::Sample s;
    try {
      s = model::ComputeSample(point.params, point.gait, workspace);
    } catch (const model::ValidationError& e) {
      s.status = model::SampleStatus::kIntegratorFailed;
      s.message = e.what();
    }
    Record(offset, point.gait.touchdown_angle_rad, s, MicrosecondsSince(begin), protocol::SampleRole::kEvaluation,
           samples);
  }
  if (outcome.status != model::OptimumStatus::kOk) samples.roles[FallbackPoint(samples, first)] = protocol::SampleRole::kOptimum;
  optima.push_back(outcome);
}

// A transient failure inside cell `failed`: the cells before it go out as the job's last batch,
// without the failed cell's partial samples.
void HandBack(protocol::SampleColumns& samples, std::vector<protocol::SearchOutcome>& optima, std::uint32_t failed,
              const BatchSink& sink) {
  protocol::SampleColumns kept;
  kept.Clear(samples.field_count);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples.offsets[i] != failed) kept.AppendRow(samples, i);
  }
  std::erase_if(optima, [&](const protocol::SearchOutcome& o) { return o.offset == failed; });
  sink(std::move(kept), std::move(optima), true);
}

void RunAdaptive(const spec::SweepSpec& spec, std::uint64_t begin, std::span<const std::uint32_t> offsets,
                 model::Workspace& workspace, const BatchSink& sink, const std::function<bool()>& cancelled) {
  protocol::SampleColumns samples;
  samples.Clear(model::SampleFields().size());
  std::vector<protocol::SearchOutcome> optima;
  for (std::size_t n = 0; n < offsets.size(); ++n) {
    if (cancelled && cancelled()) break;
    try {
      SearchCell(spec, offsets[n], spec::PointAt(spec, begin + offsets[n]), workspace, samples, optima);
    } catch (const std::exception& e) {
      // Not physics: the cell's search is dropped whole (its samples with it), the rest goes back.
      HandBack(samples, optima, offsets[n], sink);
      throw TransientFailure(std::string("search of cell ") + std::to_string(offsets[n]) + ": " + e.what());
    }
    const bool last = n + 1 == offsets.size();
    if (samples.size() >= kBatchSamples || last) {
      sink(std::move(samples), std::move(optima), last);
      samples.Clear(model::SampleFields().size());
      optima.clear();
    }
  }
}

}  // namespace

void RunJob(const spec::SweepSpec& spec, std::uint64_t begin, std::uint64_t end,
            std::span<const std::uint32_t> offsets, model::Workspace& workspace,
            const BatchSink& sink, const std::function<bool()>& cancelled) {
  std::vector<std::uint32_t> all;
  if (offsets.empty()) {
    for (std::uint64_t i = 0; i < end - begin; ++i) all.push_back(static_cast<std::uint32_t>(i));
    offsets = all;
  }
  if (spec.optimize) {
    RunAdaptive(spec, begin, offsets, workspace, sink, cancelled);
    return;
  }
  protocol::SampleColumns batch;
  batch.Clear(model::SampleFields().size());
  model::WarmStart warm;
  PendingLine pending;
  std::uint64_t cell = UINT64_MAX;
  for (std::size_t n = 0; n < offsets.size(); ++n) {
    if (cancelled && cancelled()) break;
    const std::uint64_t idx = begin + offsets[n];
    const spec::Point point = spec::PointAt(spec, idx);
    if (point.cell != cell) {
      pending.Flush(workspace, batch);
      warm = model::WarmStart();  // a new theta0 line
      cell = point.cell;
    }
    const auto start = Clock::now();
    model::Sample sample;
    try {
      model::Validate(point.params, point.gait);
      sample = model::ComputeSample(point.params, point.gait, workspace, warm.Guess(point.gait.touchdown_angle_rad),
                                    model::StabilityTiming::kDeferred);
    } catch (const model::ValidationError& e) {
      // The spec was validated before dispatch; a point that still fails is reported, not fatal.
      sample.status = model::SampleStatus::kIntegratorFailed;
      sample.message = e.what();
    } catch (const std::exception& e) {
      // Not physics (memory, an internal error): never stored as a result. What is done goes out
      // as the job's last batch, so the coordinator re-issues the rest at once; the samples still
      // waiting for their stability are dropped with the point (recomputed with the rest).
      sink(std::move(batch), {}, true);
      throw TransientFailure("point " + std::to_string(idx) + ": " + e.what());
    }
    const double wall_time_us = MicrosecondsSince(start);
    if (model::HasGait(sample)) {
      warm.Remember(point.gait.touchdown_angle_rad, sample.apex_speed_m_per_s,
                    sample.stats.measured_curvature);
    }
    pending.Add(point.params, offsets[n], point.gait, std::move(sample), wall_time_us);
    const bool last = n + 1 == offsets.size();
    if (pending.Full() || last) pending.Flush(workspace, batch);
    if (batch.size() >= kBatchSamples || last) {
      sink(std::move(batch), {}, last);
      batch.Clear(model::SampleFields().size());
    }
  }
}

}  // namespace hopsweep::worker
