#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/protocol/messages.h"

// A worker's bookkeeping, free of DDS, threads and clocks (as the coordinator's Scheduler is):
// the assignments it holds, which ones it has already seen (a coordinator that takes an
// assignment for lost sends it again), which sweeps have ended (their queued jobs are dropped
// and their running ones stopped), how many more jobs it can take, and since when it has been
// idle. The WorkerNode calls it under its one mutex; tests call it directly.

namespace hopsweep::worker {

// One assignment with the participant that sent it (a restarted coordinator numbers attempts
// from 0 again, so a job's identity includes its sender).
struct HeldJob {
  std::string source;
  protocol::Assignment assignment;
};

enum class Admission {
  kQueued,
  kCopy,      // an assignment already received (same sender, sweep, job and attempt)
  kEnded,     // its sweep has ended: sent before the end reached this worker
  kNotForMe,  // addressed to another worker
  kReleased,  // arrived while stopping, or without a spec this worker has: handed back with the next request
  kNotBound,  // from another coordinator than the one this worker serves
  kDropped,   // a drop: the job was forgotten (queued) or is stopping (running)
};

class WorkerCore {
 public:
  // now: seconds on any monotonic clock, the same one for every call.
  WorkerCore(std::string worker_id, int threads, double now);

  const std::string& id() const { return id_; }
  int threads() const { return threads_; }

  // The first coordinator that assigns work binds the worker: assignments and progress from any
  // other participant are ignored until that one is gone (Unbind) or has been silent for
  // kBoundSilentS (`now` given; a killed coordinator is noticed by DDS only at its lease's end,
  // and its replacement's assignments must not wait for that).
  Admission Admit(protocol::Assignment assignment, std::string source, double now = -1);
  // A message from `source` (a coordinator's progress or assignment) at `now`.
  void Heard(const std::string& source, double now);
  bool FromBound(const std::string& source) const { return bound_.empty() || source == bound_; }
  // `source` left the domain: if it was the bound coordinator, the next one to assign binds.
  void Unbind(const std::string& source);
  const std::string& bound() const { return bound_; }
  // When the coordinator served (or last served) was last heard; 0 if never.
  double bound_heard() const { return bound_heard_; }
  // The oldest queued job, now counted as running; none when the queue is empty.
  std::optional<HeldJob> StartNext();
  // A job StartNext() gave has ended (finished, stopped or failed).
  void Finish(const HeldJob& job, double now);
  // A running job should stop at its next point: its sweep has ended, or it was dropped.
  bool Stopped(const protocol::JobRef& job) const;

  // This worker's previous process crashed computing `job` (crash_journal.h): named in the next
  // requests, kCrashReports of them once a coordinator has assigned work, so it is heard across
  // a lost message or a coordinator restart (the coordinator counts it once).
  void ReportCrash(protocol::JobRef job);

  // The sweep has ended: its queued jobs are dropped (returned: how many) and HasEnded() is true
  // for it from now on. Repeats are ignored (0).
  std::size_t EndSweep(const std::string& sweep_id, double now);
  bool HasEnded(const std::string& sweep_id) const;
  // The sweep runs again (`hopsweep retry`): its assignments are taken again.
  void ReopenSweep(const std::string& sweep_id);
  // The sweep's spec has been read (and is kept), or used again: its later assignments may come
  // without it, and the requests say so, the latest first. An assignment without a spec this
  // worker has is handed back. At most kKeptSpecs are kept, for a worker that serves for months
  // sees thousands of sweeps: beyond, those of ended sweeps and then the least recently used,
  // never one with a job queued or running here, are forgotten and returned, so the node lets
  // their parsed specs go (such a sweep's next assignment comes with its spec again).
  std::vector<std::string> NoteSpec(const std::string& sweep_id);
  static constexpr std::size_t kKeptSpecs = protocol::kMaxNamedSpecs;
  bool HasSpec(const std::string& sweep_id) const { return specs_.count(sweep_id) > 0; }
  // Counts the sweeps ended and running jobs dropped so far: a running job need only look itself
  // up (Stopped) when this changes.
  std::uint64_t sweeps_ended() const { return sweeps_ended_; }

  // Stopping: every queued job, and any assignment that still arrives, is handed back with the
  // next request; no more are taken.
  void Stop(double now);
  bool stopping() const { return stopping_; }

  // The next work request: credits (one job per thread plus one queued, so a thread never waits
  // for a round trip; none once stopping), received jobs, the jobs held (their leases are
  // renewed) and the jobs handed back since the last request (given back once).
  protocol::WorkRequest NextRequest(const protocol::WorkerInfo& info);

  std::size_t queued() const { return queue_.size(); }
  int running() const { return static_cast<int>(running_.size()); }
  bool busy() const { return !queue_.empty() || !running_.empty(); }
  std::uint64_t received() const { return received_; }
  // Messages dropped unread: another protocol version, malformed, or for another worker.
  std::uint64_t ignored() const { return ignored_; }
  void CountIgnored() { ++ignored_; }
  // When the worker last became idle (nothing queued or running), or last heard a coordinator
  // appear while idle; its creation if neither.
  double idle_since() const { return idle_since_; }
  void CoordinatorAppeared(double now) { MarkIdleIfSo(now); }

 private:
  using AssignmentKey = std::tuple<std::string, std::string, std::uint64_t, std::uint32_t>;
  void Remember(AssignmentKey key);
  void MarkIdleIfSo(double now);
  bool HasJobOf(const std::string& sweep_id) const;
  std::optional<std::string> ForgetOneSpec();

  std::string id_;
  int threads_;
  std::deque<HeldJob> queue_;
  std::vector<protocol::JobRef> running_;
  std::vector<protocol::JobRef> to_release_;
  std::set<protocol::JobRef> dropped_;  // running jobs told to stop
  std::optional<protocol::JobRef> crashed_;
  int crash_reports_left_ = 0;
  std::set<AssignmentKey> seen_;  // (source, sweep, job, attempt), the latest kRemembered
  std::deque<AssignmentKey> seen_order_;
  std::set<std::string> specs_;   // sweeps whose spec was read (NoteSpec)
  std::deque<std::string> spec_order_;  // the same, least recently used first
  std::set<std::string> ended_;   // the latest kRememberedEnds sweeps that ended
  std::deque<std::string> ended_order_;
  std::uint64_t sweeps_ended_ = 0;
  std::uint64_t received_ = 0;
  std::uint64_t ignored_ = 0;
  bool stopping_ = false;
  double idle_since_ = 0;
  std::string bound_;  // participant key of the coordinator served; empty until the first assignment
  double bound_heard_ = 0;  // when the bound coordinator was last heard
};

}  // namespace hopsweep::worker
