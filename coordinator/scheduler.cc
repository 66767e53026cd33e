#include "coordinator/scheduler.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string_view>

#include "coordinator/scheduler_internal.h"
#include "core/spec/spec_error.h"

namespace hopsweep::coordinator {
namespace {

std::string NewSweepId(const std::string& name) {
  static std::mt19937_64 rng(std::random_device{}() ^
                             static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  char suffix[8];
  std::snprintf(suffix, sizeof suffix, "%06llx", static_cast<unsigned long long>(rng() & 0xffffff));
  std::string clean;
  for (char c : name) clean += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '-';
  return clean + "-" + suffix;
}

// Who stands behind a worker id: the part before its first '/'. On a secured domain that is the
// certificate's name (several processes of one identity run as NAME/SUFFIX, docs/security.md);
// elsewhere ids are whatever their writers chose, and this only groups more of them.
std::string_view IdentityOf(std::string_view worker_id) { return worker_id.substr(0, worker_id.find('/')); }

// Whether a worker's request names the job of this assignment (the same attempt) as held.
bool Names(const std::vector<protocol::JobRef>& named, const protocol::Assignment& a) {
  return std::any_of(named.begin(), named.end(), [&](const protocol::JobRef& ref) {
    return ref.job == a.job && ref.attempt == a.attempt && ref.sweep_id == a.sweep_id;
  });
}

}  // namespace

void RateMeter::Add(double now, std::uint64_t n) {
  events_.push_back({now, n});
  while (!events_.empty() && events_.front().first < now - kWindow) events_.pop_front();
}

double RateMeter::Rate(double now) const {
  std::uint64_t n = 0;
  double first = now;
  for (const auto& [t, k] : events_) {
    if (t >= now - kWindow) {
      n += k;
      first = std::min(first, t);
    }
  }
  return static_cast<double>(n) / std::max(now - first, 0.5);
}

Scheduler::Scheduler(store::ResultsStore& store, JobTransport& transport, SchedulerOptions options)
    : store_(store), transport_(transport), options_(options) {}

Scheduler::~Scheduler() = default;

Scheduler::Sweep* Scheduler::Find(const std::string& id) {
  auto it = sweeps_.find(id);
  return it == sweeps_.end() ? nullptr : it->second.get();
}

Scheduler::Sweep* Scheduler::FindSerial(std::uint32_t serial) {
  for (auto& [id, sweep] : sweeps_) {
    if (sweep->serial == serial) return sweep.get();
  }
  return nullptr;
}

void Scheduler::AddSweep(const store::SweepRow& row, spec::SweepSpec spec, double now) {
  auto sweep = std::make_unique<Sweep>();
  sweep->serial = next_serial_++;
  sweep->row = row;
  sweep->spec = std::move(spec);
  sweep->job_size = spec::JobSize(sweep->spec);
  sweep->job_count = spec::JobCount(sweep->spec);
  sweep->jobs.resize(sweep->job_count);
  const std::vector<std::uint32_t> done = store_.DoneCountsPerJob(row.id, sweep->job_size, sweep->job_count);
  std::vector<bool> quarantined(sweep->job_count, false);
  for (const store::QuarantinedJob& q : store_.Quarantined(row.id)) {
    if (q.job < sweep->job_count) quarantined[q.job] = true;
  }
  for (std::uint64_t j = 0; j < sweep->job_count; ++j) {
    const spec::JobRange range = spec::JobAt(sweep->spec, j);
    Sweep::Job& job = sweep->jobs[j];
    job.attempt = job.next_attempt = options_.first_attempt;
    const auto size = static_cast<std::uint32_t>(range.end - range.begin);
    job.remaining = size > done[j] ? size - done[j] : 0;
    if (job.remaining == 0) {
      job.status = JobStatus::kDone;  // a quarantined job's late results filled it
    } else if (quarantined[j]) {
      job.status = JobStatus::kQuarantined;
      ++sweep->quarantined;
    } else {
      ++sweep->unfinished;
    }
  }
  const store::SweepCounts counts = store_.Counts(row.id);
  sweep->done = counts.done;
  sweep->failed = counts.failed;
  sweep->duplicates = row.duplicates;
  sweep->refused_samples = row.refused_samples;
  sweep->last_now = now;
  round_robin_.push_back(row.id);
  Sweep& ref = *sweep;
  sweeps_[row.id] = std::move(sweep);
  ResumeChecks(ref);
  MaybeFinish(ref);
}

void Scheduler::Resume(double now) {
  bool resumed = false;
  for (store::SweepRow& row : store_.Sweeps()) {
    if (row.state != protocol::SweepState::kRunning || Find(row.id)) continue;
    spec::SweepSpec spec;
    try {
      spec = spec::ParseSpec(row.spec_text, row.name + " (stored)", options_.limits);
    } catch (const std::exception& e) {
      // Served no more, and said why; every other sweep goes on.
      row.state = protocol::SweepState::kHeld;
      row.message = std::string("held: its stored spec no longer validates: ") + e.what();
      store_.SetState(row.id, row.state, row.message);
      auto held = std::make_unique<Sweep>();
      held->serial = next_serial_++;
      held->row = row;
      sweeps_[row.id] = std::move(held);
      continue;
    }
    AddSweep(row, std::move(spec), now);
    Find(row.id)->resumed = true;
    resumed = true;
  }
  if (resumed) {
    adopt_until_ = now + options_.adopt_window_s;
    adopt_from_first_request_ = true;
  }
}

SubmitResult Scheduler::Submit(const std::string& spec_text, const std::string& source, double now,
                               const Requester& owner, const std::string& request) {
  SubmitResult result;
  if (!request.empty()) {
    // The same request again (resent across a restart): its answer, not a second sweep.
    for (const store::SweepRow& row : store_.Sweeps()) {
      if (row.request != request) continue;
      result.ok = true;
      result.sweep_id = row.id;
      result.total = row.total;
      if (const Sweep* s = Find(row.id)) result.jobs = s->job_count;
      return result;
    }
  }
  spec::SweepSpec spec;
  try {
    spec = spec::ParseSpec(spec_text, source, options_.limits);
  } catch (const spec::SpecError& e) {
    result.error = e.what();
    return result;  // nothing written
  }
  // Refused up front rather than failing part-way with the disk full.
  const double needed = static_cast<double>(spec.total_points) * kStoredBytesPerPoint;
  if (const std::optional<std::uint64_t> free = store_.FreeBytes(); free && needed > static_cast<double>(*free)) {
    char text[256];
    std::snprintf(text, sizeof text, "%s: %llu points need about %.1f MB of database space; %.1f MB are free for %s",
                  source.c_str(), static_cast<unsigned long long>(spec.total_points), needed / 1e6,
                  static_cast<double>(*free) / 1e6, store_.path().c_str());
    result.error = text;
    return result;
  }
  store::SweepRow row;
  row.id = NewSweepId(spec.name);
  row.owner = owner.subject;
  row.request = request;
  row.name = spec.name;
  row.spec_text = spec_text;
  row.state = protocol::SweepState::kRunning;
  row.total = spec.total_points;
  row.job_size = spec::JobSize(spec);
  store_.CreateSweep(row);
  result.ok = true;
  result.sweep_id = row.id;
  result.total = spec.total_points;
  result.jobs = spec::JobCount(spec);
  AddSweep(row, std::move(spec), now);
  for (auto& [id, worker] : workers_) Dispatch(*worker, now);
  return result;
}

bool Scheduler::Cancel(const std::string& sweep_id, const Requester& requester, std::string& error) {
  Sweep* sweep = Find(sweep_id);
  if (!sweep || sweep->row.state != protocol::SweepState::kRunning) {
    error = store_.Sweep(sweep_id) ? "sweep " + sweep_id + " is not running" : "unknown sweep id " + sweep_id;
    return false;
  }
  if (!sweep->row.owner.empty() && requester.subject != sweep->row.owner && !requester.admin) {
    error = "sweep " + sweep_id + " belongs to " + sweep->row.owner + ": only its owner or an admin may cancel it";
    return false;
  }
  sweep->retry.clear();
  sweep->orphans.clear();
  sweep->holders.clear();
  for (Sweep::Job& job : sweep->jobs) {
    if (job.status == JobStatus::kPending || job.status == JobStatus::kAssigned) {
      job.status = JobStatus::kQuarantined;  // never dispatched again
    }
  }
  sweep->running.clear();
  sweep->coverage.clear();
  sweep->checks.clear();
  sweep->unfinished = 0;
  for (auto& [id, worker] : workers_) {
    for (auto it = worker->holding.begin(); it != worker->holding.end();) {
      it = it->first.first == sweep_id ? worker->holding.erase(it) : std::next(it);
    }
  }
  sweep->row.state = protocol::SweepState::kCancelled;
  sweep->row.message = "cancelled with " + std::to_string(sweep->done) + " of " + std::to_string(sweep->row.total) +
                       " points done";
  store_.SetState(sweep_id, sweep->row.state, sweep->row.message);
  round_robin_.erase(std::remove(round_robin_.begin(), round_robin_.end(), sweep_id), round_robin_.end());
  // Kept, like a finished sweep, so its end is reported (progress, `hopsweep run`) and workers
  // hear of it and drop its jobs.
  return true;
}

std::uint32_t Scheduler::Retry(const std::string& sweep_id, const Requester& requester, double now,
                               std::string& error) {
  Sweep* sweep = Find(sweep_id);
  if (!sweep) {
    // Ended before this coordinator started: read it back (its counts, its quarantined jobs).
    std::optional<store::SweepRow> row = store_.Sweep(sweep_id);
    if (!row) {
      error = "unknown sweep id " + sweep_id;
      return 0;
    }
    if (row->state == protocol::SweepState::kDone || row->state == protocol::SweepState::kIncomplete) {
      try {
        AddSweep(*row, spec::ParseSpec(row->spec_text, row->name + " (stored)", options_.limits), now);
      } catch (const std::exception& e) {
        error = "sweep " + sweep_id + " cannot be retried: its stored spec no longer validates: " + e.what();
        return 0;
      }
      sweep = Find(sweep_id);
    }
  }
  const protocol::SweepState state = sweep ? sweep->row.state : store_.Sweep(sweep_id)->state;
  if (!sweep || state == protocol::SweepState::kCancelled || state == protocol::SweepState::kHeld) {
    error = "sweep " + sweep_id + " is " + std::string(protocol::Name(state)) + ": only a sweep with quarantined " +
            "jobs can be retried";
    return 0;
  }
  if (!sweep->row.owner.empty() && requester.subject != sweep->row.owner && !requester.admin) {
    error = "sweep " + sweep_id + " belongs to " + sweep->row.owner + ": only its owner or an admin may retry it";
    return 0;
  }
  if (sweep->quarantined == 0) {
    error = "sweep " + sweep_id + " has no quarantined job to retry (" + std::string(protocol::Name(state)) + ", " +
            std::to_string(sweep->done) + " of " + std::to_string(sweep->row.total) + " points stored)";
    return 0;
  }
  // Each runs as a job never tried: pending, no failures, first in line in job order.
  const std::uint32_t retried = sweep->quarantined;
  for (std::uint64_t j = 0; j < sweep->job_count; ++j) {
    Sweep::Job& job = sweep->jobs[j];
    if (job.status != JobStatus::kQuarantined) continue;
    job.status = JobStatus::kPending;
    job.failures = 0;
    sweep->retry.push_back(j);
    ++sweep->unfinished;
  }
  sweep->quarantined = 0;
  store_.Unquarantine(sweep_id);
  sweep->row.state = protocol::SweepState::kRunning;
  sweep->row.message = "retrying " + std::to_string(retried) + " quarantined job(s)";
  store_.SetState(sweep_id, sweep->row.state, sweep->row.message);
  if (std::find(round_robin_.begin(), round_robin_.end(), sweep_id) == round_robin_.end()) {
    round_robin_.push_back(sweep_id);
  }
  // Dispatched at the next tick or request, after the coordinator has said the sweep runs again:
  // a worker that heard it end refuses its jobs until it hears that.
  return retried;
}

void Scheduler::OnWorkRequest(const protocol::WorkRequest& r, double now) {
  if (adopt_from_first_request_) {
    // Workers find a restarted coordinator some time after it has resumed (discovery, a loaded
    // machine): the window runs from when the first of them is heard.
    adopt_from_first_request_ = false;
    adopt_until_ = std::max(adopt_until_, now + options_.adopt_window_s);
  }
  if (auto known = workers_.find(r.worker.id); known != workers_.end() && r.received_jobs < known->second->received) {
    // Fewer jobs received than this worker already said: a new process under the same id (the
    // worker was killed and started again). The old one's jobs died with it.
    OnWorkerLost(r.worker.id, now);
  }
  auto& slot = workers_[r.worker.id];
  if (!slot) {
    // A worker new to this coordinator (it restarted, or the worker came back) has received
    // jobs from an earlier one: start the in-flight count from what it reports.
    slot = std::make_unique<Worker>();
    slot->assigned_total = r.received_jobs;
    slot->received = r.received_jobs;
    // Never more jobs than a worker of the size it first announced asks for: one per thread and
    // one queued (a later request cannot claim more threads).
    slot->announced_credits = std::min(r.worker.threads, options_.max_threads) + 1;
    slot->info = r.worker;
    slot->info.threads = slot->announced_credits - 1;
  }
  Worker& worker = *slot;
  worker.info.host = r.worker.host;
  worker.info.build_version = r.worker.build_version;
  worker.last_seen = now;
  worker.received = std::max(worker.received, r.received_jobs);
  // Its assignments of these sweeps leave the spec out (as many as a worker names; it hands back
  // one that reaches it without a spec it has, and that one comes again with it).
  worker.specs = {r.specs.begin(),
                  r.specs.begin() + static_cast<std::ptrdiff_t>(std::min(r.specs.size(), protocol::kMaxNamedSpecs))};
  RenewOrAdopt(worker, r.held, now);
  TakeBack(worker, r.released);
  TakeCrashReports(worker, r.crashed);
  // Assignments still in flight count against the credits the worker reported; and however
  // often it asks, it never holds more jobs than a worker of its first announced size would.
  // In flight: fewer received than sent, and only jobs it still holds here and does not name. An
  // assignment that never arrived and whose job then ended here (completed by an earlier holder,
  // re-issued) stays in the counts' difference forever: counted there alone, two such losses
  // would starve a one-thread worker for good.
  const auto unnamed = static_cast<std::uint64_t>(std::count_if(worker.holding.begin(), worker.holding.end(), [&](const auto& h) {
    return !h.second.adopted && !Names(r.held, h.second.assignment);
  }));
  const std::uint64_t sent_not_received =
      worker.assigned_total > worker.received ? worker.assigned_total - worker.received : 0;
  const std::uint64_t in_flight = std::min(sent_not_received, unnamed);
  const std::uint64_t asked = r.credits > in_flight ? r.credits - in_flight : 0;
  // And never more than it has shown it computes: a few jobs at first, two more per batch stored.
  const std::uint64_t cap = std::min<std::uint64_t>(worker.announced_credits,
                                                    options_.unproven_jobs + 2 * worker.stored_batches);
  const std::uint64_t room = cap > worker.holding.size() ? cap - worker.holding.size() : 0;
  worker.credits = static_cast<std::uint32_t>(std::min(asked, room));
  if (in_flight > 0) ResendUnreceived(worker, r.held, in_flight, now);
  Dispatch(worker, now);
}

void Scheduler::RenewOrAdopt(Worker& worker, const std::vector<protocol::JobRef>& held, double now) {
  // A worker that says it still holds a job (queued or running) is computing it: its lease runs
  // from now, so a job longer than the lease is not re-issued while its worker is alive. A job
  // it holds that is pending here (this coordinator restarted, or took it back when the worker
  // went quiet) is its again, under the worker's attempt, instead of being computed twice.
  for (const protocol::JobRef& ref : held) {
    Sweep* sweep = Find(ref.sweep_id);
    if (!sweep || ref.job >= sweep->job_count) continue;
    Sweep::Job& job = sweep->jobs[ref.job];
    if (job.status == JobStatus::kAssigned) {
      auto it = sweep->running.find(ref.job);
      // Renewed only while the worker stores points: naming a job is not computing it.
      const double lease_s = options_.lease_ms / 1000.0;
      if (it != sweep->running.end() && it->second.worker == worker.info.id && job.attempt == ref.attempt &&
          now - worker.last_progress <= lease_s) {
        it->second.deadline = std::max(it->second.deadline, now + lease_s);
      }
    } else if (job.status == JobStatus::kPending && worker.holding.size() < worker.announced_credits &&
               HeldAnAttempt(*sweep, ref.job, worker.info.id, ref.attempt)) {
      protocol::Assignment a;
      a.worker_id = worker.info.id;
      if (!PrepareJob(*sweep, ref.job, a)) continue;  // every point was stored meanwhile
      a.attempt = ref.attempt;
      Assign(*sweep, ref.job, worker, ref.attempt, now, /*send=*/false);
      worker.holding[{ref.sweep_id, ref.job}] = {a, now, now, true};
      ++counters_.adopted;
    }
  }
}

void Scheduler::TakeBack(Worker& worker, const std::vector<protocol::JobRef>& released) {
  // A stopping worker's queued jobs, never started: pending again at once, first in line (in
  // the order it held them), and not counted as failures (nothing went wrong with them).
  for (auto it = released.rbegin(); it != released.rend(); ++it) {
    Sweep* sweep = Find(it->sweep_id);
    if (!sweep || it->job >= sweep->job_count) continue;
    Sweep::Job& job = sweep->jobs[it->job];
    const auto running = sweep->running.find(it->job);
    if (job.status != JobStatus::kAssigned || running == sweep->running.end() ||
        running->second.worker != worker.info.id || job.attempt != it->attempt) {
      continue;
    }
    worker.holding.erase({it->sweep_id, it->job});
    worker.specs.erase(it->sweep_id);  // handed back perhaps for want of the spec: the next one carries it
    Release(*sweep, it->job);
    ++counters_.released;
  }
}

void Scheduler::ResendUnreceived(Worker& worker, const std::vector<protocol::JobRef>& named, std::uint64_t missing,
                                 double now) {
  // The worker says it has received fewer jobs than were sent to it. Assignments are reliable
  // but volatile: one written before the coordinator's writer had matched the worker's reader
  // (a worker that just joined) is never delivered, and its job would wait out a whole lease.
  // Jobs sent long enough ago to have arrived are sent again, unchanged, oldest first (those
  // sent before the writer had matched); the worker ignores an assignment it already has.
  std::vector<Worker::Held*> overdue;
  for (auto& [key, held] : worker.holding) {
    if (!held.adopted && !Names(named, held.assignment) && now - held.sent_at >= kResendAfterS) overdue.push_back(&held);
  }
  std::sort(overdue.begin(), overdue.end(), [](auto* a, auto* b) { return a->first_sent_at < b->first_sent_at; });
  if (overdue.size() > missing) overdue.resize(missing);
  for (Worker::Held* held : overdue) {
    held->sent_at = now;
    ++counters_.resent;
    transport_.Assign(held->assignment);
  }
}

void Scheduler::LinkStoredPoints(Sweep& sweep, const spec::JobRange& range, std::vector<std::uint64_t>& done) {
  // Points an earlier sweep already computed are linked, not recomputed. A point can only be
  // stored already if its cell (theta0 line) is: one lookup per line instead of one per point
  // spares a fresh sweep the reuse lookups altogether.
  std::vector<store::WantedPoint> missing;
  spec::PointCursor points(sweep.spec);
  const std::uint64_t line = spec::Theta0Count(sweep.spec);  // a grid cell is idx / line
  std::size_t d = 0;
  for (std::uint64_t idx = range.begin; idx < range.end;) {
    const std::uint64_t line_end = std::min(range.end, (idx / line + 1) * line);
    const std::size_t first_done = d;
    while (d < done.size() && done[d] < line_end) ++d;
    if (d - first_done < line_end - idx) {  // some point of this line is not stored yet
      points.At(idx);
      if (store_.HasCell(points.cell_hash())) {
        for (std::size_t k = first_done; idx < line_end; ++idx) {
          if (k < d && done[k] == idx) {
            ++k;
            continue;
          }
          missing.push_back({idx, points.cell_hash(), points.At(idx).gait.touchdown_angle_rad});
        }
      }
    }
    idx = line_end;
  }
  const std::uint64_t linked = missing.empty() ? 0 : store_.LinkExisting(sweep.row.id, missing);
  if (linked == 0) return;
  counters_.reused += linked;
  done = store_.DoneIndices(sweep.row.id, range.begin / sweep.job_size, range.begin, range.end);
  const store::SweepCounts counts = store_.Counts(sweep.row.id);
  sweep.done = counts.done;
  sweep.failed = counts.failed;
}

bool Scheduler::PrepareJob(Sweep& sweep, std::uint64_t j, protocol::Assignment& a) {
  const spec::JobRange range = spec::JobAt(sweep.spec, j);
  Sweep::Job& job = sweep.jobs[j];
  const auto size = static_cast<std::uint32_t>(range.end - range.begin);
  // Only a job with stored points (a resumed or partly answered one) or a line another sweep may
  // have computed needs the store: a fresh sweep's fresh job costs no read.
  std::vector<std::uint64_t> done;
  if (job.remaining < size) done = store_.DoneIndices(sweep.row.id, j, range.begin, range.end);
  if (!sweep.spec.optimize && done.size() < size) LinkStoredPoints(sweep, range, done);
  job.remaining = static_cast<std::uint32_t>(size - done.size());
  if (job.remaining == 0) {
    CompleteJob(sweep, j);
    return false;
  }
  if (!done.empty()) {
    std::vector<bool>& bits = sweep.coverage[j];
    bits.assign(size, false);
    for (std::uint64_t idx : done) bits[idx - range.begin] = true;
  }
  a.sweep_id = sweep.row.id;
  a.job = j;
  a.begin = range.begin;
  a.end = range.end;
  a.offsets.clear();
  if (!done.empty()) {
    const std::vector<bool>& bits = sweep.coverage[j];
    for (std::uint32_t o = 0; o < size; ++o) {
      if (!bits[o]) a.offsets.push_back(o);
    }
  }
  a.spec_text = sweep.row.spec_text;
  a.lease_ms = options_.lease_ms;
  return true;
}

std::optional<std::uint64_t> Scheduler::NextPending(Sweep& sweep, const std::string& worker, double now) {
  // Handed back and failed jobs first; then orphans whose grace is over, fresh jobs, and the
  // orphans still in their grace only when nothing else is left. A job whose verified copies
  // disagreed goes to neither of their workers (it waits in the retry line for another).
  for (auto it = sweep.retry.begin(); it != sweep.retry.end();) {
    const std::uint64_t j = *it;
    if (sweep.jobs[j].status != JobStatus::kPending) {
      it = sweep.retry.erase(it);
    } else if (Excluded(sweep, j, worker)) {
      ++it;
    } else {
      sweep.retry.erase(it);
      return j;
    }
  }
  auto next_orphan = [&](bool any) -> std::optional<std::uint64_t> {
    while (!sweep.orphans.empty() && (any || sweep.orphans.front().second + options_.orphan_grace_s <= now)) {
      const std::uint64_t j = sweep.orphans.front().first;
      sweep.orphans.pop_front();
      if (sweep.jobs[j].status != JobStatus::kPending) continue;
      if (!Excluded(sweep, j, worker)) return j;
      sweep.retry.push_back(j);
    }
    return std::nullopt;
  };
  if (const auto j = next_orphan(false)) return j;
  while (sweep.next_fresh < sweep.job_count) {
    const std::uint64_t j = sweep.next_fresh++;
    if (sweep.jobs[j].status == JobStatus::kPending) return j;
  }
  return next_orphan(true);
}

void Scheduler::Assign(Sweep& sweep, std::uint64_t j, Worker& worker, std::uint32_t attempt, double now, bool send) {
  Sweep::Job& job = sweep.jobs[j];
  job.status = JobStatus::kAssigned;
  job.attempt = attempt;
  job.next_attempt = std::max(job.next_attempt, attempt + 1);
  const double deadline = now + options_.lease_ms / 1000.0;
  sweep.running[j] = {worker.info.id, deadline};
  std::vector<std::pair<std::string, std::uint32_t>>& holders = sweep.holders[j];
  if (std::find(holders.begin(), holders.end(), std::pair(worker.info.id, attempt)) == holders.end()) {
    holders.emplace_back(worker.info.id, attempt);
  }
  deadlines_.push({deadline, sweep.serial, j, attempt});
  if (send) ++worker.assigned_total;
}

void Scheduler::Dispatch(Worker& worker, double now) {
  if (now < adopt_until_) return;  // workers are still saying which jobs they hold
  while (worker.credits > 0 && !round_robin_.empty()) {
    if (DispatchCheck(worker, now)) continue;  // [verify] second copies first: the sweep waits for them
    // Fair share: one job from each running sweep in turn.
    bool assigned = false;
    for (std::size_t tries = 0; tries < round_robin_.size() && !assigned; ++tries) {
      next_sweep_ = (next_sweep_ + 1) % round_robin_.size();
      Sweep* sweep = Find(round_robin_[next_sweep_]);
      while (sweep && !assigned) {
        const std::optional<std::uint64_t> j = NextPending(*sweep, worker.info.id, now);
        if (!j) break;
        protocol::Assignment a;
        a.worker_id = worker.info.id;
        if (!PrepareJob(*sweep, *j, a)) continue;
        if (worker.specs.count(sweep->row.id) > 0) a.spec_text.clear();
        a.attempt = sweep->jobs[*j].next_attempt;
        Assign(*sweep, *j, worker, a.attempt, now, /*send=*/true);
        worker.holding[{sweep->row.id, *j}] = {a, now, now, false};
        --worker.credits;
        transport_.Assign(a);
        assigned = true;
      }
    }
    if (!assigned) break;
  }
}

void Scheduler::CompleteJob(Sweep& sweep, std::uint64_t j, const std::string& by, std::uint32_t by_attempt) {
  Sweep::Job& job = sweep.jobs[j];
  if (job.status == JobStatus::kDone) return;
  if (job.status == JobStatus::kQuarantined) {  // its points arrived after all
    --sweep.quarantined;
    store_.Unquarantine(sweep.row.id, j);
  } else if (sweep.unfinished > 0) {
    --sweep.unfinished;
  }
  if (auto it = sweep.running.find(j); it != sweep.running.end()) {
    if (auto w = workers_.find(it->second.worker); w != workers_.end()) {
      const auto held = w->second->holding.find({sweep.row.id, j});
      // An earlier holder's results completed it: the current holder stops computing it.
      if (held != w->second->holding.end() && !by.empty() && (it->second.worker != by || job.attempt != by_attempt)) {
        protocol::Assignment drop = held->second.assignment;
        drop.drop = true;
        drop.attempt = job.attempt;
        transport_.Assign(drop);
        ++counters_.dropped;
      }
      w->second->holding.erase({sweep.row.id, j});
    }
    sweep.running.erase(it);
  }
  sweep.coverage.erase(j);
  sweep.holders.erase(j);
  job.status = JobStatus::kDone;
  if (!by.empty()) MaybeStartCheck(sweep, j);  // computed here, not all linked
  MaybeFinish(sweep);
}

void Scheduler::Release(Sweep& sweep, std::uint64_t j) {
  sweep.running.erase(j);
  sweep.jobs[j].status = JobStatus::kPending;
  sweep.retry.push_front(j);
}

void Scheduler::Requeue(Sweep& sweep, std::uint64_t j, double now) {
  // Not a failure of the job: its worker was lost, or paused or cut off past the lease. It waits
  // behind fresh work for a grace period, so a worker that comes back can still answer it.
  if (auto it = sweep.running.find(j); it != sweep.running.end()) {
    if (auto w = workers_.find(it->second.worker); w != workers_.end()) w->second->holding.erase({sweep.row.id, j});
    sweep.running.erase(it);
  }
  sweep.jobs[j].status = JobStatus::kPending;
  sweep.orphans.push_back({j, now});
  ++counters_.reissued;
}

void Scheduler::FailJob(Sweep& sweep, std::uint64_t j, const std::string& why) {
  // One piece of evidence against the job itself. Below the threshold it stays as it is (a
  // running job keeps its worker; a pending one waits its turn); at the threshold it is
  // quarantined and never handed out again (its points are reported missing).
  Sweep::Job& job = sweep.jobs[j];
  if (job.status != JobStatus::kPending && job.status != JobStatus::kAssigned) return;
  ++job.failures;
  if (job.failures < options_.max_failures) return;
  if (auto it = sweep.running.find(j); it != sweep.running.end()) {
    if (auto w = workers_.find(it->second.worker); w != workers_.end()) w->second->holding.erase({sweep.row.id, j});
    sweep.running.erase(it);
  }
  job.status = JobStatus::kQuarantined;
  ++sweep.quarantined;
  if (sweep.unfinished > 0) --sweep.unfinished;
  store_.Quarantine(sweep.row.id, {j, job.failures, why});
  MaybeFinish(sweep);
}

void Scheduler::TakeCrashReports(Worker& worker, const std::vector<protocol::JobRef>& crashed) {
  // A worker restarted after a crash names the job its crashed thread was computing; it repeats
  // the report for a while, so each (worker, attempt) counts once. Only a worker that held an
  // attempt of the job may report against it, and only an attempt this coordinator gave it counts
  // as itself: a claim it cannot check (an attempt from before its restart, or one it gave
  // someone else or no one) counts once per identity and job, whatever attempt and whichever of
  // the identity's worker ids it names, so one identity cannot quarantine a job alone.
  constexpr std::size_t kRemembered = 4096;
  constexpr std::uint32_t kUncheckedAttempt = UINT32_MAX;
  for (const protocol::JobRef& ref : crashed) {
    Sweep* sweep = Find(ref.sweep_id);
    if (!sweep || ref.job >= sweep->job_count) continue;
    // A job already quarantined (or done) takes no more evidence: a crash that happened while
    // the report that quarantined it was on its way is not counted.
    const JobStatus status = sweep->jobs[ref.job].status;
    if (status != JobStatus::kPending && status != JobStatus::kAssigned) continue;
    const bool given = GaveAttempt(*sweep, ref.job, worker.info.id, ref.attempt);
    if (!given && !HeldAnAttempt(*sweep, ref.job, worker.info.id, ref.attempt)) continue;
    auto key = std::make_tuple(given ? worker.info.id : std::string(IdentityOf(worker.info.id)), ref.sweep_id, ref.job,
                               given ? ref.attempt : kUncheckedAttempt);
    if (!crash_seen_.insert(key).second) continue;
    crash_order_.push_back(std::move(key));
    if (crash_order_.size() > kRemembered) {
      crash_seen_.erase(crash_order_.front());
      crash_order_.pop_front();
    }
    ++counters_.crash_reports;
    FailJob(*sweep, ref.job,
            "worker " + worker.info.id + " crashed computing it (attempt " + std::to_string(ref.attempt) + ")");
  }
}

bool Scheduler::HeldAnAttempt(const Sweep& sweep, std::uint64_t j, const std::string& worker,
                              std::uint32_t attempt) const {
  const Sweep::Job& job = sweep.jobs[j];
  const auto running = sweep.running.find(j);
  if (running != sweep.running.end() && running->second.worker == worker && job.attempt == attempt) return true;
  if (const auto h = sweep.holders.find(j); h != sweep.holders.end()) {
    for (const auto& [holder, given] : h->second) {
      if (holder == worker) return true;
    }
  }
  // A resumed sweep's job may have been this worker's before the restart: believed, unless it
  // names the attempt this coordinator gave someone else.
  return sweep.resumed && (running == sweep.running.end() || job.attempt != attempt);
}

bool Scheduler::GaveAttempt(const Sweep& sweep, std::uint64_t j, const std::string& worker,
                            std::uint32_t attempt) const {
  const auto h = sweep.holders.find(j);
  return h != sweep.holders.end() &&
         std::find(h->second.begin(), h->second.end(), std::pair(worker, attempt)) != h->second.end();
}

void Scheduler::OnWorkerLost(const std::string& worker_id, double now) {
  auto it = workers_.find(worker_id);
  if (it == workers_.end()) return;
  const auto holding = it->second->holding;
  workers_.erase(it);
  for (const auto& [key, held] : holding) {
    Sweep* sweep = Find(key.first);
    if (!sweep) continue;
    const auto running = sweep->running.find(key.second);
    if (running != sweep->running.end() && running->second.worker == worker_id) Requeue(*sweep, key.second, now);
  }
  for (auto& [id, worker] : workers_) Dispatch(*worker, now);
}

void Scheduler::Tick(double now) {
  std::vector<std::string> silent;
  for (auto& [id, worker] : workers_) {
    if (now - worker->last_seen > options_.worker_timeout_s) silent.push_back(id);
  }
  for (const std::string& id : silent) OnWorkerLost(id, now);
  // Leases, earliest first: only the expired (or renewed) ones are looked at.
  while (!deadlines_.empty() && deadlines_.top().at <= now) {
    const Deadline d = deadlines_.top();
    deadlines_.pop();
    Sweep* sweep = FindSerial(d.sweep);
    if (!sweep || d.job >= sweep->job_count) continue;
    const auto running = sweep->running.find(d.job);
    if (running == sweep->running.end() || sweep->jobs[d.job].attempt != d.attempt) continue;  // done or re-issued
    if (running->second.deadline > now) {
      deadlines_.push({running->second.deadline, d.sweep, d.job, d.attempt});  // renewed meanwhile
      continue;
    }
    Requeue(*sweep, d.job, now);  // the lease expired: its worker is slow, paused or cut off
  }
  ReviewChecks(now);
  for (auto& [id, sweep] : sweeps_) sweep->last_now = now;
  for (auto& [id, worker] : workers_) Dispatch(*worker, now);
}

void Scheduler::MaybeFinish(Sweep& sweep) {
  // A cancelled (or held) sweep stays so whatever arrives late. An ended one is finished again:
  // late results of a quarantined job change its message, and once they fill its last missing
  // point it is done. A sweep with points missing never reads done.
  if (sweep.row.state == protocol::SweepState::kCancelled || sweep.row.state == protocol::SweepState::kHeld) return;
  if (sweep.unfinished > 0 || !sweep.checks.empty()) return;
  const bool missing = sweep.quarantined > 0;
  const protocol::SweepState state = missing ? protocol::SweepState::kIncomplete : protocol::SweepState::kDone;
  const std::string message = missing ? std::to_string(sweep.quarantined) + " job(s) quarantined after " +
                                            std::to_string(options_.max_failures) +
                                            " failures; their points are missing (hopsweep retry " + sweep.row.id +
                                            " runs them again)"
                                      : "";
  if (state == sweep.row.state && message == sweep.row.message) return;
  sweep.row.state = state;
  sweep.row.message = message;
  store_.SetState(sweep.row.id, state, message);
}

std::vector<protocol::Progress> Scheduler::Progress() const {
  std::vector<protocol::Progress> out;
  for (const auto& [id, sweep] : sweeps_) {
    protocol::Progress p;
    p.sweep_id = id;
    p.name = sweep->row.name;
    p.owner = sweep->row.owner;
    p.state = sweep->row.state;
    p.total = sweep->row.total;
    p.done = sweep->done;
    p.failed = sweep->failed;
    p.duplicates = sweep->duplicates;
    p.refused_samples = sweep->refused_samples;
    p.quarantined_jobs = sweep->quarantined;
    p.samples_per_s = sweep->rate.Rate(sweep->last_now);
    const double left = static_cast<double>(p.total > p.done ? p.total - p.done : 0);
    p.eta_s = p.samples_per_s > 0 ? left / p.samples_per_s : -1;
    p.message = sweep->row.message;
    p.recomputed = sweep->duplicates + sweep->refused_samples;
    p.workers_alive = WorkersAlive();
    out.push_back(p);
  }
  return out;
}

std::uint32_t Scheduler::WorkersAlive() const { return static_cast<std::uint32_t>(workers_.size()); }

std::vector<WorkerStatus> Scheduler::Workers(double now) const {
  std::vector<WorkerStatus> out;
  for (const auto& [id, w] : workers_) {
    out.push_back({w->info, w->rate.Rate(now), now - w->last_seen, static_cast<std::uint32_t>(w->holding.size())});
  }
  return out;
}

bool Scheduler::HasActiveSweeps() const {
  for (const auto& [id, sweep] : sweeps_) {
    if (sweep->row.state == protocol::SweepState::kRunning) return true;
  }
  return false;
}

bool Scheduler::IsFinished(const std::string& sweep_id) const {
  auto it = sweeps_.find(sweep_id);
  return it != sweeps_.end() && protocol::HasEnded(it->second->row.state);
}

}  // namespace hopsweep::coordinator
