#include <algorithm>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "coordinator/scheduler.h"
#include "coordinator/scheduler_internal.h"
#include "core/model/sample_fields.h"
#include "core/spec/verify_pick.h"

// [verify] (docs/sweep-spec.md): BOINC's answer to workers that lie. A chosen job (a fraction,
// picked from the sweep id and the job number, so a restart picks the same) is computed a second
// time, once complete, by a worker that computed none of its stored points; the copies' point
// rows are compared bit for bit (status, angle and every output: the physics is deterministic
// for one model version, which every stored and every taken batch carries). A mismatch discards
// the stored copy (its points are missing again, and no other sweep links them) and has a third
// worker, one of neither copy, compute the job; that copy is stored without another check. Both
// workers are named in the job's `verifications` row, for `hopsweep invalidate`.

namespace hopsweep::coordinator {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    if (comma > at) out.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return out;
}

// Row `i` of `a` and row `k` of `b` hold the same result, to the bit.
bool SameBits(const protocol::SampleColumns& a, std::size_t i, const protocol::SampleColumns& b, std::size_t k) {
  const auto va = a.row_values(i), vb = b.row_values(k);
  return a.statuses[i] == b.statuses[k] && va.size() == vb.size() &&
         std::memcmp(&a.theta0_rad[i], &b.theta0_rad[k], sizeof(double)) == 0 &&
         std::memcmp(va.data(), vb.data(), va.size_bytes()) == 0;
}

}  // namespace

bool Scheduler::Excluded(const Sweep& sweep, std::uint64_t job, const std::string& worker) const {
  const auto it = sweep.excluded.find(job);
  return it != sweep.excluded.end() && Contains(it->second, worker);
}

void Scheduler::ResumeChecks(Sweep& sweep) {
  if (!(sweep.spec.verify_fraction > 0)) return;
  std::vector<bool> recorded(sweep.job_count, false);
  for (const store::VerificationRow& row : store_.Verifications(sweep.row.id)) {
    if (row.job >= sweep.job_count) continue;
    recorded[row.job] = true;
    if (row.outcome == store::VerifyOutcome::kMatch) {
      ++sweep.verified;
      continue;
    }
    ++sweep.mismatches;
    std::vector<std::string> excluded = Split(row.stored_by);
    excluded.push_back(row.checked_by);
    sweep.excluded[row.job] = std::move(excluded);
  }
  for (std::uint64_t j = 0; j < sweep.job_count; ++j) {
    if (!recorded[j] && sweep.jobs[j].status == JobStatus::kDone) MaybeStartCheck(sweep, j);
  }
}

void Scheduler::MaybeStartCheck(Sweep& sweep, std::uint64_t j) {
  if (!spec::IsVerifiedJob(sweep.row.id, j, sweep.spec.verify_fraction) || sweep.excluded.count(j) > 0 ||
      sweep.checks.count(j) > 0) {
    return;
  }
  Sweep::Check check;
  for (const store::JobBlock& block : store_.JobBlocks(sweep.row.id, j)) {
    if (!Contains(check.stored_by, block.worker_id)) check.stored_by.push_back(block.worker_id);
  }
  if (check.stored_by.empty()) return;  // every point linked from earlier sweeps: nothing computed here
  sweep.checks[j] = std::move(check);
}

bool Scheduler::DispatchCheck(Worker& worker, double now) {
  if (worker.credits == 0) return false;
  for (const std::string& id : round_robin_) {
    Sweep* sweep = Find(id);
    if (!sweep) continue;
    for (auto& [j, check] : sweep->checks) {
      if (!check.worker.empty() || Contains(check.stored_by, worker.info.id) || worker.holding.count({id, j}) > 0) {
        continue;
      }
      const spec::JobRange range = spec::JobAt(sweep->spec, j);
      protocol::Assignment a;
      a.worker_id = worker.info.id;
      a.sweep_id = id;
      a.job = j;
      a.begin = range.begin;
      a.end = range.end;
      a.spec_text = sweep->row.spec_text;
      a.lease_ms = options_.lease_ms;
      a.attempt = sweep->jobs[j].next_attempt++;  // never reused: the worker takes it as new
      check.worker = worker.info.id;
      check.attempt = a.attempt;
      check.deadline = now + options_.lease_ms / 1000.0;
      check.copy.Clear(model::SampleFields().size());
      check.got.assign(range.end - range.begin, false);
      worker.holding[{id, j}] = {a, now, now, false};
      ++worker.assigned_total;
      --worker.credits;
      transport_.Assign(a);
      return true;
    }
  }
  return false;
}

bool Scheduler::TakeCheckResults(Sweep& sweep, const protocol::ResultBatch& batch, double now) {
  if (Excluded(sweep, batch.job, batch.worker.id)) {
    ++counters_.not_holder;  // one of the copies that disagreed: not believed for this job again
    CountRefused(sweep, batch);
    return true;
  }
  const auto it = sweep.checks.find(batch.job);
  if (it == sweep.checks.end() || it->second.worker != batch.worker.id || it->second.attempt != batch.attempt) {
    return false;
  }
  Sweep::Check& check = it->second;
  protocol::SampleColumns samples;
  if (!protocol::Unpack(batch.samples, samples) || samples.field_count != model::SampleFields().size()) {
    ++counters_.malformed;
    return true;
  }
  counters_.verify_samples += samples.size();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::uint32_t offset = samples.offsets[i];
    if (samples.roles[i] == protocol::SampleRole::kEvaluation || offset >= check.got.size() || check.got[offset]) continue;
    check.got[offset] = true;
    check.copy.AppendRow(samples, i);
  }
  if (auto w = workers_.find(batch.worker.id); w != workers_.end()) w->second->last_seen = now;
  if (std::all_of(check.got.begin(), check.got.end(), [](bool b) { return b; })) {
    FinishCheck(sweep, batch.job, now);
  } else if (batch.last) {
    // Finished with points missing (a failure that is not physics): another worker checks it.
    if (auto w = workers_.find(check.worker); w != workers_.end()) w->second->holding.erase({sweep.row.id, batch.job});
    check.worker.clear();
  }
  return true;
}

void Scheduler::FinishCheck(Sweep& sweep, std::uint64_t j, double now) {
  Sweep::Check check = std::move(sweep.checks.at(j));
  sweep.checks.erase(j);
  if (auto w = workers_.find(check.worker); w != workers_.end()) w->second->holding.erase({sweep.row.id, j});
  // The stored copy's point rows by offset; an offset linked from an earlier sweep has none (not
  // computed here) and is not compared.
  const std::vector<store::JobBlock> blocks = store_.JobBlocks(sweep.row.id, j);
  std::unordered_map<std::uint32_t, std::pair<const protocol::SampleColumns*, std::size_t>> stored;
  for (const store::JobBlock& block : blocks) {
    for (std::size_t r = 0; r < block.samples.size(); ++r) {
      if (block.samples.roles[r] != protocol::SampleRole::kEvaluation) stored[block.samples.offsets[r]] = {&block.samples, r};
    }
  }
  std::uint64_t differing = 0;
  for (std::size_t i = 0; i < check.copy.size(); ++i) {
    const auto found = stored.find(check.copy.offsets[i]);
    if (found != stored.end() && !SameBits(check.copy, i, *found->second.first, found->second.second)) ++differing;
  }
  const bool match = differing == 0;
  store_.RecordVerification({sweep.row.id, j, match ? store::VerifyOutcome::kMatch : store::VerifyOutcome::kMismatch,
                             Joined(check.stored_by), check.worker, differing});
  if (match) {
    ++sweep.verified;
    ++counters_.verified;
    MaybeFinish(sweep);
    return;
  }
  ++sweep.mismatches;
  ++counters_.verify_mismatches;
  std::fprintf(stderr,
               "hopsweep-coordinator: job %llu of %s: %llu point(s) differ between the copies of %s and %s; both "
               "discarded, a third worker computes it\n",
               static_cast<unsigned long long>(j), sweep.row.id.c_str(), static_cast<unsigned long long>(differing),
               Joined(check.stored_by).c_str(), check.worker.c_str());
  const spec::JobRange range = spec::JobAt(sweep.spec, j);
  store_.DiscardJob(sweep.row.id, j, range.begin, range.end);
  std::vector<std::string> excluded = check.stored_by;
  excluded.push_back(check.worker);
  sweep.excluded[j] = std::move(excluded);
  Sweep::Job& job = sweep.jobs[j];
  job.status = JobStatus::kPending;
  job.remaining = static_cast<std::uint32_t>(range.end - range.begin -
                                             store_.DoneIndices(sweep.row.id, j, range.begin, range.end).size());
  sweep.coverage.erase(j);
  sweep.retry.push_back(j);
  ++sweep.unfinished;
  const store::SweepCounts counts = store_.Counts(sweep.row.id);
  sweep.done = counts.done;
  sweep.failed = counts.failed;
  for (auto& [id, worker] : workers_) Dispatch(*worker, now);
}

void Scheduler::ReviewChecks(double now) {
  // A check copy whose worker was lost or whose lease ran out goes to another worker.
  for (auto& [id, sweep] : sweeps_) {
    for (auto& [j, check] : sweep->checks) {
      if (check.worker.empty()) continue;
      const auto w = workers_.find(check.worker);
      if (w != workers_.end() && now <= check.deadline) continue;
      if (w != workers_.end()) w->second->holding.erase({id, j});
      check.worker.clear();
    }
  }
}

}  // namespace hopsweep::coordinator
