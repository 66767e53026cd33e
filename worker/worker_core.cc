#include "worker/worker_core.h"

#include <algorithm>

namespace hopsweep::worker {
namespace {

// Far more assignments than can be in flight at once (threads + 1): only re-sent copies of
// recent ones come back.
constexpr std::size_t kRemembered = 4096;
// Sweeps end a few at a time; an ended sweep is heard of again for ~5 s.
constexpr std::size_t kRememberedEnds = 256;
// Requests that name a crash once a coordinator assigns work: 5 s at the 0.2 s request period,
// past a lost message and a coordinator's 0.5 s adoption window.
constexpr int kCrashReports = 25;
// A coordinator publishes progress every 0.5 s while it has a sweep running (which it has while
// this worker holds a job of it): silent for three periods, it is gone or stopped.
constexpr double kBoundSilentS = 1.5;

protocol::JobRef RefOf(const protocol::Assignment& a) { return {a.sweep_id, a.job, a.attempt}; }

}  // namespace

WorkerCore::WorkerCore(std::string worker_id, int threads, double now)
    : id_(std::move(worker_id)), threads_(std::max(1, threads)), idle_since_(now) {}

Admission WorkerCore::Admit(protocol::Assignment a, std::string source, double now) {
  if (a.worker_id != id_) {
    ++ignored_;
    return Admission::kNotForMe;
  }
  if (!FromBound(source) && !(now >= 0 && now - bound_heard_ > kBoundSilentS)) {
    ++ignored_;
    return Admission::kNotBound;
  }
  bound_ = source;
  if (now >= 0) bound_heard_ = now;
  if (a.drop) {
    // Another holder's results completed it: forgotten if queued, stopped if running.
    const protocol::JobRef ref = RefOf(a);
    std::erase_if(queue_, [&](const HeldJob& j) { return RefOf(j.assignment) == ref; });
    if (std::find(running_.begin(), running_.end(), ref) != running_.end() && dropped_.insert(ref).second) {
      ++sweeps_ended_;
    }
    return Admission::kDropped;
  }
  if (ended_.count(a.sweep_id) > 0) return Admission::kEnded;
  AssignmentKey key{source, a.sweep_id, a.job, a.attempt};
  if (seen_.count(key) > 0) return Admission::kCopy;
  Remember(std::move(key));
  ++received_;
  if (stopping_ || (a.spec_text.empty() && !HasSpec(a.sweep_id))) {
    // Stopping; or sent without its spec on the word of a request from before this worker lost
    // it (a restart the coordinator has not noticed): handed back, to come again with the spec.
    to_release_.push_back(RefOf(a));
    return Admission::kReleased;
  }
  queue_.push_back({std::move(source), std::move(a)});
  return Admission::kQueued;
}

void WorkerCore::Heard(const std::string& source, double now) {
  if (source == bound_) bound_heard_ = std::max(bound_heard_, now);
}

void WorkerCore::Unbind(const std::string& source) {
  if (source == bound_) bound_.clear();
}

void WorkerCore::Remember(AssignmentKey key) {
  seen_.insert(key);
  seen_order_.push_back(std::move(key));
  if (seen_order_.size() > kRemembered) {
    seen_.erase(seen_order_.front());
    seen_order_.pop_front();
  }
}

std::optional<HeldJob> WorkerCore::StartNext() {
  if (queue_.empty()) return std::nullopt;
  HeldJob job = std::move(queue_.front());
  queue_.pop_front();
  running_.push_back(RefOf(job.assignment));
  return job;
}

void WorkerCore::Finish(const HeldJob& job, double now) {
  const auto it = std::find(running_.begin(), running_.end(), RefOf(job.assignment));
  if (it != running_.end()) running_.erase(it);
  dropped_.erase(RefOf(job.assignment));
  MarkIdleIfSo(now);
}

bool WorkerCore::Stopped(const protocol::JobRef& job) const {
  return HasEnded(job.sweep_id) || dropped_.count(job) > 0;
}

void WorkerCore::ReportCrash(protocol::JobRef job) {
  crashed_ = std::move(job);
  crash_reports_left_ = kCrashReports;
}

void WorkerCore::MarkIdleIfSo(double now) {
  if (!busy()) idle_since_ = now;
}

std::size_t WorkerCore::EndSweep(const std::string& sweep_id, double now) {
  if (!ended_.insert(sweep_id).second) return 0;
  ++sweeps_ended_;
  ended_order_.push_back(sweep_id);
  if (ended_order_.size() > kRememberedEnds) {
    ended_.erase(ended_order_.front());
    ended_order_.pop_front();
  }
  const std::size_t before = queue_.size();
  std::erase_if(queue_, [&](const HeldJob& j) { return j.assignment.sweep_id == sweep_id; });
  const std::size_t dropped = before - queue_.size();
  if (dropped > 0) MarkIdleIfSo(now);
  return dropped;
}

bool WorkerCore::HasEnded(const std::string& sweep_id) const { return ended_.count(sweep_id) > 0; }

void WorkerCore::ReopenSweep(const std::string& sweep_id) {
  if (ended_.erase(sweep_id) == 0) return;
  std::erase(ended_order_, sweep_id);
}

std::vector<std::string> WorkerCore::NoteSpec(const std::string& sweep_id) {
  std::vector<std::string> forgotten;
  if (!specs_.insert(sweep_id).second) {
    std::erase(spec_order_, sweep_id);  // used again: the most recent
    spec_order_.push_back(sweep_id);
    return forgotten;
  }
  spec_order_.push_back(sweep_id);
  while (spec_order_.size() > kKeptSpecs) {
    std::optional<std::string> one = ForgetOneSpec();
    if (!one) break;  // every kept spec has a job here: over the bound until one ends
    forgotten.push_back(std::move(*one));
  }
  return forgotten;
}

std::optional<std::string> WorkerCore::ForgetOneSpec() {
  // An ended sweep's first, then the least recently used. The newest is never the one forgotten;
  // one whose job is queued here would come back without its spec, and a running one holds its
  // own reference, but both are skipped all the same.
  for (const bool ended_only : {true, false}) {
    for (auto it = spec_order_.begin(); it + 1 != spec_order_.end(); ++it) {
      if (HasJobOf(*it) || (ended_only && !HasEnded(*it))) continue;
      std::string forgotten = std::move(*it);
      spec_order_.erase(it);
      specs_.erase(forgotten);
      return forgotten;
    }
  }
  return std::nullopt;
}

bool WorkerCore::HasJobOf(const std::string& sweep_id) const {
  return std::any_of(queue_.begin(), queue_.end(), [&](const HeldJob& j) { return j.assignment.sweep_id == sweep_id; }) ||
         std::any_of(running_.begin(), running_.end(), [&](const protocol::JobRef& r) { return r.sweep_id == sweep_id; });
}

void WorkerCore::Stop(double now) {
  stopping_ = true;
  for (const HeldJob& j : queue_) to_release_.push_back(RefOf(j.assignment));
  queue_.clear();
  MarkIdleIfSo(now);
}

protocol::WorkRequest WorkerCore::NextRequest(const protocol::WorkerInfo& info) {
  protocol::WorkRequest r;
  r.worker = info;
  const int busy_slots = static_cast<int>(queue_.size() + running_.size());
  r.credits = stopping_ ? 0 : static_cast<std::uint32_t>(std::max(0, threads_ + 1 - busy_slots));
  r.received_jobs = received_;
  r.held = running_;
  for (const HeldJob& j : queue_) r.held.push_back(RefOf(j.assignment));
  r.released = std::move(to_release_);
  to_release_.clear();
  for (auto it = spec_order_.rbegin(); it != spec_order_.rend() && r.specs.size() < protocol::kMaxNamedSpecs; ++it) {
    if (!HasEnded(*it)) r.specs.push_back(*it);
  }
  if (crashed_ && crash_reports_left_ > 0) {
    r.crashed.push_back(*crashed_);
    if (!bound_.empty()) --crash_reports_left_;  // heard by a coordinator that assigns work
  }
  return r;
}

}  // namespace hopsweep::worker
