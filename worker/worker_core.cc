#include "worker/worker_core.h"

#include <algorithm>

namespace hopsweep::worker {
namespace {

// Far more assignments than can be in flight at once (threads + 1): only re-sent copies of
// recent ones come back.
constexpr std::size_t kRemembered = 4096;
// Sweeps end a few at a time; an ended sweep is heard of again for ~5 s.
constexpr std::size_t kRememberedEnds = 256;

protocol::JobRef RefOf(const protocol::Assignment& a) { return {a.sweep_id, a.job, a.attempt}; }

}  // namespace

WorkerCore::WorkerCore(std::string worker_id, int threads, double now)
    : id_(std::move(worker_id)), threads_(std::max(1, threads)), idle_since_(now) {}

Admission WorkerCore::Admit(protocol::Assignment a, std::string source) {
  if (a.worker_id != id_) {
    ++ignored_;
    return Admission::kNotForMe;
  }
  if (!FromBound(source)) {
    ++ignored_;
    return Admission::kNotBound;
  }
  bound_ = source;
  if (ended_.count(a.sweep_id) > 0) return Admission::kEnded;
  AssignmentKey key{source, a.sweep_id, a.job, a.attempt};
  if (seen_.count(key) > 0) return Admission::kCopy;
  Remember(std::move(key));
  ++received_;
  if (stopping_) {
    to_release_.push_back(RefOf(a));
    return Admission::kReleased;
  }
  queue_.push_back({std::move(source), std::move(a)});
  return Admission::kQueued;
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
  MarkIdleIfSo(now);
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
  return r;
}

}  // namespace hopsweep::worker
