#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "coordinator/job_transport.h"
#include "core/protocol/sample_block.h"
#include "core/spec/job_plan.h"
#include "core/spec/point_cursor.h"
#include "core/spec/sweep_spec.h"
#include "core/store/results_store.h"

// The coordinator's brain, free of DDS and threads: accepts sweeps, cuts them into jobs, hands
// jobs to workers that ask (pull with credits), re-issues the jobs of lost workers and of
// expired leases, quarantines jobs that fail too often, and records every result exactly once
// through the store. It believes no one: a result is stored only from the worker that holds
// that job's current attempt, computed by this model version, in the shape this sweep asks for.
// Time is passed in (seconds, monotonic) so tests drive it. Bookkeeping is a few bytes per job
// and a deadline heap: nothing per tick grows with the number of jobs.

namespace hopsweep::coordinator {

struct SchedulerOptions {
  std::uint32_t lease_ms = 30000;    // a job not heard of for this long is re-issued
  std::uint32_t max_failures = 3;    // crashes + expired leases before quarantine
  double worker_timeout_s = 10.0;    // a worker silent this long is treated as lost
  spec::SpecLimits limits;
  // Attempt number of a job's first assignment. A scheduler rebuilt inside a running coordinator
  // starts elsewhere, so workers never take its assignments for copies of its predecessor's.
  std::uint32_t first_attempt = 0;
  // After Resume() found running sweeps, new jobs wait this long for the workers to say which
  // jobs they already hold (their requests name them), so those are adopted, not computed twice.
  double adopt_window_s = 1.0;
};

struct SchedulerCounters {
  std::uint64_t malformed = 0;      // results that fail validation (ignored)
  std::uint64_t stale = 0;          // results for unknown sweeps (ignored)
  std::uint64_t duplicates = 0;     // results for points already stored (harmless)
  std::uint64_t not_holder = 0;     // results from a worker not holding that job's attempt (dropped)
  std::uint64_t refused_samples = 0;  // the samples of those batches: computed again by the holder
  std::uint64_t wrong_model = 0;    // results computed by another model version (dropped)
  std::uint64_t reissued = 0;       // jobs handed out again after a loss or expired lease
  std::uint64_t reused = 0;         // points linked from earlier sweeps instead of computed
  std::uint64_t resent = 0;         // assignments sent again because the worker never got them
  std::uint64_t released = 0;       // queued jobs a stopping worker handed back
  std::uint64_t adopted = 0;        // jobs a worker already held after a coordinator restart
};

// What the coordinator knows of one worker, for `status` and the dashboard.
struct WorkerStatus {
  protocol::WorkerInfo info;
  double samples_per_s = 0;    // points it stored over the last few seconds
  double last_seen_s = 0;      // seconds since its last message
  std::uint32_t held_jobs = 0; // jobs it holds (queued or running)
};

struct SubmitResult {
  bool ok = false;
  std::string sweep_id;
  std::string error;
  std::uint64_t total = 0;
  std::uint64_t jobs = 0;
};

// Who asks: the certificate subject on a secured domain (empty otherwise), and whether it may act
// on sweeps it does not own.
struct Requester {
  std::string subject;
  bool admin = false;
};

class Scheduler {
 public:
  // Database bytes a stored point takes, with room to spare: ~96 are measured on real samples
  // (docs/benchmarks.md); the rest covers the write-ahead log and indexes.
  static constexpr double kStoredBytesPerPoint = 120.0;
  // An assignment unacknowledged this long after it was sent is taken as lost: far above a
  // loopback or LAN delivery (~1 ms), below the 2 s the DDS lease takes to notice a lost peer.
  static constexpr double kResendAfterS = 1.0;

  Scheduler(store::ResultsStore& store, JobTransport& transport, SchedulerOptions options);
  ~Scheduler();

  // Picks up every sweep the store says is running (after a coordinator restart). A stored spec
  // that no longer validates puts its sweep in `held` with the reason; the others are served.
  void Resume(double now);

  // Parses and validates the spec first: a rejected sweep writes nothing. `request` names the
  // client's request: a submit with a request already stored is answered with that sweep.
  SubmitResult Submit(const std::string& spec_text, const std::string& source, double now,
                      const Requester& owner = {}, const std::string& request = "");
  // Only its owner (or an admin) may cancel a sweep; anyone may on an unsecured domain.
  bool Cancel(const std::string& sweep_id, const Requester& requester, std::string& error);
  // Runs the sweep's quarantined jobs again, their failure counts reset, and the sweep is running
  // again (an incomplete one ended before this coordinator started is read back from the store).
  // Refused for an unknown sweep, a cancelled or held one, or one with nothing quarantined; as
  // cancel, only by its owner (or an admin). Returns how many jobs run again (0: see error).
  std::uint32_t Retry(const std::string& sweep_id, const Requester& requester, double now, std::string& error);

  // Renews the leases of the jobs the worker holds, adopts those it holds that are pending here,
  // takes back the ones it released, and hands it as many jobs as its credits allow.
  void OnWorkRequest(const protocol::WorkRequest& request, double now);
  // Checks the batch; what fails is counted and dropped, never thrown.
  void OnResults(const protocol::ResultBatch& batch, double now);
  void OnWorkerLost(const std::string& worker_id, double now);
  // Lease expiry, worker timeouts, dispatch to idle workers.
  void Tick(double now);

  // One entry per sweep in memory (running, and ended ones still reported).
  std::vector<protocol::Progress> Progress() const;
  std::uint32_t WorkersAlive() const;
  std::vector<WorkerStatus> Workers(double now) const;
  const SchedulerCounters& counters() const { return counters_; }
  bool HasActiveSweeps() const;
  bool IsFinished(const std::string& sweep_id) const;

 private:
  struct Sweep;
  struct Worker;
  struct Deadline {
    double at;
    std::uint32_t sweep;  // Sweep::serial
    std::uint64_t job;
    std::uint32_t attempt;
    bool operator>(const Deadline& other) const { return at > other.at; }
  };
  struct Checked;

  Sweep* Find(const std::string& id);
  Sweep* FindSerial(std::uint32_t serial);
  void AddSweep(const store::SweepRow& row, spec::SweepSpec spec, double now);
  void Dispatch(Worker& worker, double now);
  std::optional<std::uint64_t> NextPending(Sweep& sweep);
  void Assign(Sweep& sweep, std::uint64_t job, Worker& worker, std::uint32_t attempt, double now, bool send);
  void ResendUnreceived(Worker& worker, std::uint64_t missing, double now);
  void RenewOrAdopt(Worker& worker, const std::vector<protocol::JobRef>& held, double now);
  void TakeBack(Worker& worker, const std::vector<protocol::JobRef>& released);
  bool PrepareJob(Sweep& sweep, std::uint64_t job, protocol::Assignment& assignment);
  void LinkStoredPoints(Sweep& sweep, const spec::JobRange& range, std::vector<std::uint64_t>& done);
  bool CheckBatch(Sweep& sweep, const protocol::ResultBatch& batch, const spec::JobRange& range, Checked& out);
  std::vector<bool>& Coverage(Sweep& sweep, std::uint64_t job, const spec::JobRange& range);
  void FailJob(Sweep& sweep, std::uint64_t job, const std::string& why);
  void CountRefused(Sweep& sweep, const protocol::ResultBatch& batch);
  void CompleteJob(Sweep& sweep, std::uint64_t job);
  void Release(Sweep& sweep, std::uint64_t job);
  void MaybeFinish(Sweep& sweep);

  store::ResultsStore& store_;
  JobTransport& transport_;
  SchedulerOptions options_;
  std::map<std::string, std::unique_ptr<Sweep>> sweeps_;
  std::vector<std::string> round_robin_;
  std::size_t next_sweep_ = 0;
  std::uint32_t next_serial_ = 1;
  std::map<std::string, std::unique_ptr<Worker>> workers_;
  std::priority_queue<Deadline, std::vector<Deadline>, std::greater<Deadline>> deadlines_;
  double adopt_until_ = 0;  // no new jobs before this: workers are telling what they hold
  protocol::SampleSummary summary_;  // a batch's samples, their summary unpacked (reused)
  SchedulerCounters counters_;
};

}  // namespace hopsweep::coordinator
