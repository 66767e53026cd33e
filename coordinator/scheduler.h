#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <tuple>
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
// expired leases, quarantines jobs found to fail (docs/architecture.md, "Failures and quarantine":
// only evidence against the job counts, never a lost worker, an expired lease or a restart), and
// records every result exactly once through the store. It believes no one it did not give the
// job to: a result is stored only from a worker that holds or held an attempt of that job (here,
// or before this coordinator restarted) while points of it are missing, computed by this model
// version, in the shape this sweep asks for.
// Time is passed in (seconds, monotonic) so tests drive it. Bookkeeping is a few bytes per job
// and a deadline heap: nothing per tick grows with the number of jobs.

namespace hopsweep::coordinator {

struct SchedulerOptions {
  std::uint32_t lease_ms = 30000;    // a job not heard of for this long is re-issued
  // Pieces of evidence against a job before it is quarantined: a restarted worker's report that
  // it crashed computing it, or a worker's report that computing it failed in a way that is not
  // physics. Lost workers, expired leases and restarts are never evidence.
  std::uint32_t max_failures = 3;
  double worker_timeout_s = 10.0;    // a worker silent this long is treated as lost
  spec::SpecLimits limits;
  // Attempt number of a job's first assignment. A scheduler rebuilt inside a running coordinator
  // starts elsewhere, so workers never take its assignments for copies of its predecessor's.
  std::uint32_t first_attempt = 0;
  // After Resume() found running sweeps, new jobs wait this long (from the first work request)
  // for the workers to say which jobs they already hold (their requests name them), so those are
  // adopted, not computed twice.
  // 0.5 s: two and a half of a worker's 0.2 s request periods, each naming every job it holds.
  double adopt_window_s = 0.5;
  // The jobs of a lost worker (or of an expired lease) wait this long behind fresh jobs before
  // another worker computes them: a worker that was only paused or cut off comes back and sends
  // them (or names them as held) meanwhile, so the pause costs nothing. A sweep with no fresh
  // job left hands them out at once.
  // 15 s: a SIGSTOP of up to 10 s, plus rediscovery, plus a loaded machine.
  double orphan_grace_s = 15.0;
  // A worker announcing more compute threads is taken to have this many: no sane machine has
  // more, and a worker's credits are one job per thread plus one.
  std::uint32_t max_threads = 1024;
  // Jobs a worker may hold before it has stored anything; each batch of points it stores lets it
  // hold two more, up to its threads + 1. A worker that announces many threads and computes
  // nothing holds this many, and loses them at their lease's end (leases are renewed only while
  // the worker stores points).
  std::uint32_t unproven_jobs = 2;
};

struct SchedulerCounters {
  std::uint64_t malformed = 0;      // results that fail validation (ignored)
  std::uint64_t stale = 0;          // results for unknown sweeps (ignored)
  std::uint64_t duplicates = 0;     // results for points already stored: computed again
  std::uint64_t rewritten = 0;      // samples of batches written again and stored already (sent twice, computed once)
  std::uint64_t not_holder = 0;     // results from a worker that never held an attempt of the job (dropped)
  std::uint64_t refused_samples = 0;  // the samples of those batches: computed again by the holder
  std::uint64_t earlier_holder = 0; // batches taken from a holder of an earlier attempt (or from before a restart)
  std::uint64_t dropped = 0;        // holders told to drop a job another holder's results completed
  std::uint64_t crash_reports = 0;  // crashes restarted workers reported against a job (evidence)
  std::uint64_t wrong_model = 0;    // results computed by another model version (dropped)
  std::uint64_t reissued = 0;       // jobs handed out again after a loss, an expired lease or a failure
  std::uint64_t reused = 0;         // points linked from earlier sweeps instead of computed
  std::uint64_t resent = 0;         // assignments sent again because the worker never got them
  std::uint64_t released = 0;       // queued jobs a stopping worker handed back
  std::uint64_t adopted = 0;        // jobs a worker already held after a coordinator restart
  std::uint64_t verified = 0;       // [verify]: jobs whose second copy matched the stored one bit for bit
  std::uint64_t verify_mismatches = 0;  // ... whose copies differed: both discarded, computed by a third worker
  std::uint64_t verify_samples = 0;     // samples of second copies (the cost of verification)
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

  // Renews the leases of the jobs the worker holds (while it stores points: a worker that computes
  // nothing loses its jobs at their lease's end, without a failure counted against them), adopts
  // those it holds (or held) that are pending here,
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
  std::optional<std::uint64_t> NextPending(Sweep& sweep, const std::string& worker, double now);
  void Assign(Sweep& sweep, std::uint64_t job, Worker& worker, std::uint32_t attempt, double now, bool send);
  // Re-sends up to `missing` of the jobs it holds here that its request does not name.
  void ResendUnreceived(Worker& worker, const std::vector<protocol::JobRef>& named, std::uint64_t missing, double now);
  void RenewOrAdopt(Worker& worker, const std::vector<protocol::JobRef>& held, double now);
  void TakeBack(Worker& worker, const std::vector<protocol::JobRef>& released);
  bool PrepareJob(Sweep& sweep, std::uint64_t job, protocol::Assignment& assignment);
  void LinkStoredPoints(Sweep& sweep, const spec::JobRange& range, std::vector<std::uint64_t>& done);
  bool CheckBatch(Sweep& sweep, const protocol::ResultBatch& batch, const spec::JobRange& range, Checked& out);
  std::vector<bool>& Coverage(Sweep& sweep, std::uint64_t job, const spec::JobRange& range);
  bool HeldAnAttempt(const Sweep& sweep, std::uint64_t job, const std::string& worker, std::uint32_t attempt) const;
  // Whether this coordinator gave the worker exactly this attempt of the job (adopted ones included).
  bool GaveAttempt(const Sweep& sweep, std::uint64_t job, const std::string& worker, std::uint32_t attempt) const;
  void Requeue(Sweep& sweep, std::uint64_t job, double now);
  void FailJob(Sweep& sweep, std::uint64_t job, const std::string& why);
  void CountRefused(Sweep& sweep, const protocol::ResultBatch& batch);
  // n of the batch's samples were stored already: computed again, or only written again.
  void CountDuplicates(Sweep& sweep, const protocol::ResultBatch& batch, std::uint64_t n);
  void TakeCrashReports(Worker& worker, const std::vector<protocol::JobRef>& crashed);
  // by / by_attempt: whose results completed it; a current holder of another attempt is told to
  // drop it.
  void CompleteJob(Sweep& sweep, std::uint64_t job, const std::string& by = "", std::uint32_t by_attempt = 0);
  void Release(Sweep& sweep, std::uint64_t job);
  void MaybeFinish(Sweep& sweep);
  // [verify] (scheduler_verify.cc).
  void ResumeChecks(Sweep& sweep);
  void MaybeStartCheck(Sweep& sweep, std::uint64_t job);
  bool DispatchCheck(Worker& worker, double now);
  // Whether the batch is a check copy (taken, or dropped as a stale copy of one).
  bool TakeCheckResults(Sweep& sweep, const protocol::ResultBatch& batch, double now);
  void FinishCheck(Sweep& sweep, std::uint64_t job, double now);
  void ReviewChecks(double now);
  bool Excluded(const Sweep& sweep, std::uint64_t job, const std::string& worker) const;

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
  bool adopt_from_first_request_ = false;
  // Crash reports already counted (a worker repeats its report for a while), the latest kept.
  std::set<std::tuple<std::string, std::string, std::uint64_t, std::uint32_t>> crash_seen_;
  std::deque<std::tuple<std::string, std::string, std::uint64_t, std::uint32_t>> crash_order_;
  protocol::SampleSummary summary_;  // a batch's samples, their summary unpacked (reused)
  SchedulerCounters counters_;
};

}  // namespace hopsweep::coordinator
