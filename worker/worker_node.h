#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/model/workspace.h"
#include "core/spec/sweep_spec.h"
#include "idl/hopsweep.h"
#include "idl/participant.h"
#include "worker/worker_core.h"

// A worker process's DDS side: asks the coordinator for jobs (credits = free capacity, so it
// never hoards), computes them on N threads with one SUNDIALS context each, and publishes result
// batches. Its bookkeeping (what it holds, copies, ended sweeps, credits) is a WorkerCore; this
// class only moves messages between DDS and the core and runs the threads. When the
// coordinator's progress says a sweep has ended, its queued jobs are dropped and its running
// ones stop at the next point, their unsent samples discarded. It knows nothing of leases or
// retries: a coordinator restart is invisible to it beyond a pause, because it keeps asking and
// DDS rediscovers the new coordinator. On a secured domain (an identity in options.dds) it
// takes assignments and progress only from senders with a coordinator's identity (read from the
// writer's permission-checked partition, dds::Participant::SenderOf); the rest are refused and
// counted (refused_messages).

namespace hopsweep::worker {

struct WorkerOptions {
  int threads = 1;
  std::string worker_id;  // empty: host-pid-random
  dds::DdsConfig dds;
  double request_period_s = 0.2;  // how often it asks for work (and renews its leases)
  // > 0: Run() returns once the worker has been idle this long after it first heard from a
  // coordinator (a batch allocation ends when the sweep has no more work for it).
  double exit_when_idle_s = 0;
  // Where a crash records the job it hit (crash_journal.h), read back at the next start; empty:
  // none. hopsweep-worker sets it from its id, so a worker restarted under the same id reports.
  std::string crash_journal;
  // Tests only: crash (abort) on starting this job of any sweep, as a job that crashes every
  // worker would. Set by tests/integration/poison_worker.cc; hopsweep-worker has no flag for it.
  std::optional<std::uint64_t> test_crash_on_job;
  // Tests only: lie, changing one output of each result batch by a relative 1e-9 (a plausible
  // number no range check catches), as a worker that lies would. Set by
  // tests/integration/poison_worker.cc --lie for verify_test.sh; hopsweep-worker has no flag for it.
  bool test_lie = false;
};

class WorkerNode {
 public:
  explicit WorkerNode(WorkerOptions options);
  ~WorkerNode();
  WorkerNode(const WorkerNode&) = delete;
  WorkerNode& operator=(const WorkerNode&) = delete;

  // Serves until Stop() (or idle for exit_when_idle_s), then hands back its queued jobs,
  // finishes the running ones, publishes them and returns.
  void Run();
  // From any thread (a signal handler's thread): Run() stops asking for work at once.
  void Stop();

  const std::string& id() const { return options_.worker_id; }
  std::uint64_t ignored_messages();
  std::uint64_t refused_messages() const { return refused_.load(); }

 private:
  class AssignmentListener;
  class DiscoveryListener;
  class MatchListener;
  class ResultMatchListener;
  class ProgressListener;

  bool FromCoordinator(const eprosima::fastdds::dds::SampleInfo& info);
  void OnAssignment(protocol::Assignment assignment, std::string source);
  void OnSweepEnded(const std::string& sweep_id, const std::string& source);
  void OnSweepRunning(const std::string& sweep_id, const std::string& source);
  void ComputeLoop();
  void Compute(const HeldJob& job, model::Workspace& workspace, msg::ResultBatch& message);
  void SendRequest();
  void Wake();
  bool IdleTooLong(double now) const;
  bool Stopped(const protocol::JobRef& job);
  void Heard(const std::string& source);
  void WaitForCoordinator();
  void Deliver(msg::ResultBatch& message);
  void KeepRecent(const msg::ResultBatch& message);
  void RewriteRecent();
  // A coordinator's commit interval (0.25 s) plus its restart (0.5-3 s), with room.
  static constexpr double kKeepRecentS = 5.0;
  // At most this many (~650 kB each): all of a small worker's last 5 s, a large one's latest.
  static constexpr std::size_t kKeepRecentMax = 32;
  // How often a coordinator publishes progress while it has a sweep running.
  static constexpr double kProgressPeriodS = 0.5;
  std::shared_ptr<const spec::SweepSpec> SpecFor(const protocol::Assignment& assignment);

  WorkerOptions options_;
  protocol::WorkerInfo info_;
  std::mutex mutex_;  // guards everything below but the DDS entities
  WorkerCore core_;
  std::condition_variable work_ready_;
  std::condition_variable job_done_;
  bool draining_ = false;
  bool stop_ = false;
  bool wake_ = false;  // a coordinator just matched or a job ended: ask for work now
  bool coordinator_seen_ = false;
  std::atomic<std::uint64_t> sweeps_ended_{0};  // core_.sweeps_ended(), read without the mutex
  std::atomic<std::uint64_t> refused_{0};       // secured: not from a coordinator identity
  // Parsed specs, those the core keeps (WorkerCore::kKeptSpecs); a running job holds its own.
  std::map<std::string, std::shared_ptr<const spec::SweepSpec>> specs_;
  std::unique_ptr<AssignmentListener> assignment_listener_;
  std::unique_ptr<MatchListener> match_listener_;
  std::unique_ptr<ResultMatchListener> result_match_listener_;
  std::atomic<bool> rematched_{false};  // a results reader matched: write the recent batches again
  std::mutex recent_mutex_;
  std::deque<std::pair<double, msg::ResultBatch>> recent_;  // acknowledged batches, with when
  std::unique_ptr<ProgressListener> progress_listener_;
  std::unique_ptr<DiscoveryListener> discovery_listener_;
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* result_writer_ = nullptr;
  std::vector<std::thread> threads_;
};

}  // namespace hopsweep::worker
