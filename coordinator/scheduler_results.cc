#include <algorithm>
#include <bit>
#include <cmath>

#include "coordinator/scheduler.h"
#include "coordinator/scheduler_internal.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"

// Results, checked before anything is stored: from a worker that holds or held an attempt of the
// job (the current one or an earlier one, here or before a restart) while points of it are
// missing, by this model version, each row in the job's range with the role and angle this sweep
// asks for and finite outputs, each point new (a re-sent or re-issued batch changes nothing).
// What passes is written as one block, the worker's bytes as they are unless rows were dropped;
// what fails is counted and dropped.

namespace hopsweep::coordinator {
namespace {

// An adaptive search's angle must lie in its range, up to the rounding of the degree conversion.
constexpr double kRangeSlackRad = 1e-9;

}  // namespace

std::vector<bool>& Scheduler::Coverage(Sweep& sweep, std::uint64_t j, const spec::JobRange& range) {
  auto it = sweep.coverage.find(j);
  if (it != sweep.coverage.end()) return it->second;
  const auto size = static_cast<std::size_t>(range.end - range.begin);
  std::vector<bool>& bits = sweep.coverage[j];
  bits.assign(size, false);
  if (sweep.jobs[j].remaining < size) {  // some of it is stored: which, from the store
    for (std::uint64_t idx : store_.DoneIndices(sweep.row.id, j, range.begin, range.end)) bits[idx - range.begin] = true;
  }
  return bits;
}

bool Scheduler::CheckBatch(Sweep& sweep, const protocol::ResultBatch& batch, const spec::JobRange& range, Checked& out) {
  const protocol::SampleSummary& s = summary_;
  const spec::SweepSpec& spec = sweep.spec;
  const bool adaptive = spec.optimize.has_value();
  const std::size_t size = range.end - range.begin;
  std::vector<bool>& stored = Coverage(sweep, batch.job, range);
  std::vector<bool> kept_points(size, false);  // new points of this batch, by offset
  spec::PointCursor points(spec);
  const std::uint64_t line = spec::Theta0Count(spec);
  // A row is kept if it is well formed and (a point) new, or (a search's other sample) of a cell
  // whose point is new in this batch: so the first pass settles the points.
  auto well_formed = [&](std::size_t i) {
    const std::uint32_t offset = s.offsets[i];
    if (offset >= size || !s.finite[i]) return false;
    if (adaptive) {
      return s.roles[i] != protocol::SampleRole::kGridPoint && std::isfinite(s.theta0_rad[i]) &&
             s.theta0_rad[i] >= model::DegToRad(spec.optimize->from_deg) - kRangeSlackRad &&
             s.theta0_rad[i] <= model::DegToRad(spec.optimize->to_deg) + kRangeSlackRad;
    }
    // A grid point was computed at the grid's own angle, to the bit.
    return s.roles[i] == protocol::SampleRole::kGridPoint &&
           std::bit_cast<std::uint64_t>(s.theta0_rad[i]) ==
               std::bit_cast<std::uint64_t>(points.At(range.begin + offset).gait.touchdown_angle_rad);
  };
  std::vector<char> ok(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    ok[i] = well_formed(i);
    if (!ok[i]) {
      ++out.malformed;
      continue;
    }
    if (s.roles[i] == protocol::SampleRole::kEvaluation) continue;
    const std::uint32_t offset = s.offsets[i];
    if (stored[offset] || kept_points[offset]) {
      ok[i] = 0;
      ++out.duplicates;
      continue;
    }
    kept_points[offset] = true;
  }
  std::vector<std::uint32_t> evaluations(adaptive ? size : 0, 0);
  std::optional<std::uint64_t> last_cell;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!ok[i]) continue;
    const std::uint32_t offset = s.offsets[i];
    if (s.roles[i] == protocol::SampleRole::kEvaluation) {
      if (!kept_points[offset]) continue;  // its cell is stored already, or has no point here
      ++evaluations[offset];
    } else {
      ++out.points;
      if (!model::HasGait(s.statuses[i])) ++out.failed;
      stored[offset] = true;
    }
    const std::uint64_t idx = range.begin + offset;
    const std::uint64_t cell = adaptive ? idx : idx / line;
    const auto row = static_cast<std::uint32_t>(out.rows.size());
    if (!last_cell || *last_cell != cell) {
      const spec::Point& p = points.At(idx);
      out.runs.push_back({row, 0, points.cell_hash(), p.params, p.gait});
      last_cell = cell;
    }
    ++out.runs.back().rows;
    out.rows.push_back(static_cast<std::uint32_t>(i));
  }
  for (const protocol::SearchOutcome& o : batch.optima) {
    if (!adaptive || o.offset >= size) {
      ++out.malformed;
      continue;
    }
    if (kept_points[o.offset]) out.searches.push_back({range.begin + o.offset, o, evaluations[o.offset]});
  }
  return !out.rows.empty();
}

void Scheduler::CountRefused(Sweep& sweep, const protocol::ResultBatch& batch) {
  // Computed, then thrown away: the cost of a fault, shown per sweep (status, list, dashboard).
  // The count is the block header's (not validated: a display figure only).
  const std::uint64_t n = protocol::PackedSampleCount(batch.samples);
  sweep.refused_samples += n;
  counters_.refused_samples += n;
  store_.AddRefusedSamples(sweep.row.id, n);
}

void Scheduler::CountDuplicates(Sweep& sweep, const protocol::ResultBatch& batch, std::uint64_t n) {
  if (n == 0) return;
  // A batch its worker wrote again, stored already as it is: sent twice, computed once. Anything
  // else already stored was computed again (a re-issued job, an earlier holder's copy).
  if (batch.rewritten && store_.HasBlock(sweep.row.id, batch.job, batch.begin, batch.worker.id, batch.samples)) {
    counters_.rewritten += n;
    return;
  }
  counters_.duplicates += n;
  sweep.duplicates += n;
  store_.AddDuplicates(sweep.row.id, n);
}

void Scheduler::OnResults(const protocol::ResultBatch& batch, double now) {
  Sweep* sweep = Find(batch.sweep_id);
  if (!sweep || sweep->jobs.empty()) {
    ++counters_.stale;
    return;
  }
  if (batch.model_version != HOPSWEEP_MODEL_VERSION) {
    ++counters_.wrong_model;  // another model's numbers are not this sweep's points
    return;
  }
  if (batch.job >= sweep->job_count) {
    ++counters_.malformed;
    return;
  }
  const spec::JobRange range = spec::JobAt(sweep->spec, batch.job);
  if (batch.begin != range.begin) {
    ++counters_.malformed;
    return;
  }
  if (TakeCheckResults(*sweep, batch, now)) return;  // [verify]: scheduler_verify.cc
  Sweep::Job& job = sweep->jobs[batch.job];
  if (job.status == JobStatus::kDone) {
    // Every point of it is stored: a re-sent or re-issued copy changes nothing.
    CountDuplicates(*sweep, batch, protocol::PackedSampleCount(batch.samples));
    return;
  }
  const auto running = sweep->running.find(batch.job);
  const bool current =
      running != sweep->running.end() && running->second.worker == batch.worker.id && job.attempt == batch.attempt;
  if (!current && !HeldAnAttempt(*sweep, batch.job, batch.worker.id, batch.attempt)) {
    ++counters_.not_holder;  // it was never this worker's job: what it says of it is not believed
    CountRefused(*sweep, batch);
    return;
  }
  if (!protocol::UnpackSummary(batch.samples, summary_) || summary_.field_count != model::SampleFields().size()) {
    ++counters_.malformed;
    return;
  }
  Checked checked;
  const bool any = CheckBatch(*sweep, batch, range, checked);
  counters_.malformed += checked.malformed;
  CountDuplicates(*sweep, batch, checked.duplicates);
  // Nothing usable: not even taken as "finished with points missing", so a bad batch fails no job.
  if (!any) return;
  {
    std::vector<std::uint8_t> filtered;
    if (checked.rows.size() != summary_.size()) {  // something was dropped: store only the rest
      protocol::SampleColumns all, kept;
      protocol::Unpack(batch.samples, all);  // accepts what UnpackSummary accepted
      kept.Clear(all.field_count);
      for (std::uint32_t i : checked.rows) kept.AppendRow(all, i);
      filtered = protocol::Pack(kept);
    }
    store::BlockWrite block{batch.sweep_id, batch.job, range.begin,
                            {batch.worker.id, batch.worker.host, batch.worker.build_version},
                            batch.model_version, filtered.empty() ? std::span<const std::uint8_t>(batch.samples)
                                                                  : std::span<const std::uint8_t>(filtered),
                            std::move(checked.runs), static_cast<std::uint32_t>(checked.rows.size()),
                            checked.points, checked.failed, std::move(checked.searches)};
    store_.RecordBlock(block);
    sweep->done += checked.points;
    sweep->failed += checked.failed;
    sweep->rate.Add(now, checked.points);
    job.remaining = job.remaining > checked.points ? job.remaining - checked.points : 0;
  }
  if (auto it = workers_.find(batch.worker.id); it != workers_.end()) {
    it->second->last_seen = now;
    it->second->rate.Add(now, checked.points);
    if (checked.points > 0) {
      ++it->second->stored_batches;
      it->second->last_progress = now;
    }
  }
  // Results of an earlier attempt are as good as the current one's: every point is checked and
  // stored once whoever computed it; the current holder is told to drop what is then complete.
  if (!current) ++counters_.earlier_holder;
  if (job.remaining == 0) {
    CompleteJob(*sweep, batch.job, batch.worker.id, batch.attempt);
  } else if (batch.last && current) {
    // The worker says it is finished but points are missing (it reports a failure that is not
    // physics): evidence against the job; the rest is handed out again.
    FailJob(*sweep, batch.job, "worker " + batch.worker.id + " finished the job with points missing");
    if (job.status == JobStatus::kAssigned) {
      if (auto w = workers_.find(batch.worker.id); w != workers_.end()) w->second->holding.erase({sweep->row.id, batch.job});
      Release(*sweep, batch.job);
      ++counters_.reissued;
    }
  }
}

}  // namespace hopsweep::coordinator
