#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "coordinator/scheduler.h"

// The scheduler's private state, shared by its two source files (scheduler.cc: sweeps, workers,
// dispatch and leases; scheduler_results.cc: checking and recording results).

namespace hopsweep::coordinator {

enum class JobStatus : std::uint8_t { kPending, kAssigned, kDone, kQuarantined };

// Samples per second over a sliding window of about five seconds.
class RateMeter {
 public:
  void Add(double now, std::uint64_t n);
  double Rate(double now) const;

 private:
  static constexpr double kWindow = 5.0;
  std::deque<std::pair<double, std::uint64_t>> events_;
};

struct Scheduler::Sweep {
  std::uint32_t serial = 0;  // names it in the deadline heap
  store::SweepRow row;
  spec::SweepSpec spec;
  std::uint64_t job_size = 0;
  std::uint64_t job_count = 0;
  // 16 bytes per job whatever its state: a 10^9-point sweep's ~500k jobs take 8 MB.
  struct Job {
    std::uint32_t remaining = 0;     // points without a stored result
    std::uint32_t attempt = 0;       // of its current (or last) assignment
    std::uint32_t next_attempt = 0;  // the next assignment's: never reused, so copies are recognised
    std::uint16_t failures = 0;
    JobStatus status = JobStatus::kPending;
  };
  std::vector<Job> jobs;
  struct Running {
    std::string worker;
    double deadline = 0;  // renewed by the worker's requests while it holds the job
  };
  std::unordered_map<std::uint64_t, Running> running;
  // Every worker given an attempt of a job that is not done yet, the current holder included:
  // their results are taken while points of the job are missing (dropped when it is done).
  // With the attempt each was given (a worker given several appears once per attempt).
  std::unordered_map<std::uint64_t, std::vector<std::pair<std::string, std::uint32_t>>> holders;
  // Jobs of lost workers and expired leases, with when: behind fresh jobs for a grace period.
  std::deque<std::pair<std::uint64_t, double>> orphans;
  // Resumed after a restart: who held its unfinished jobs before is not known, so a worker's
  // claim to have held one is believed (docs/architecture.md).
  bool resumed = false;
  // Which points of a job are stored, for jobs with results in flight (dropped when done).
  std::unordered_map<std::uint64_t, std::vector<bool>> coverage;
  std::deque<std::uint64_t> retry;  // jobs to hand out again, first in line
  std::uint64_t next_fresh = 0;     // jobs below it have been handed out (or were done)
  std::uint64_t unfinished = 0;     // jobs pending or assigned
  std::uint64_t done = 0;
  std::uint64_t failed = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t refused_samples = 0;  // of batches from a worker not holding the job
  std::uint32_t quarantined = 0;
  RateMeter rate;
  double last_now = 0;
  // [verify] (scheduler_verify.cc): the chosen jobs' second copies, from completion until they
  // are compared; the sweep is not finished while any is open.
  struct Check {
    std::vector<std::string> stored_by;  // whose copy is stored: the check goes to someone else
    std::string worker;                  // computing the check copy; empty: waiting for one
    std::uint32_t attempt = 0;
    double deadline = 0;
    protocol::SampleColumns copy;        // the check copy's point rows, as they arrive
    std::vector<bool> got;               // by offset
  };
  std::map<std::uint64_t, Check> checks;
  // Jobs whose copies disagreed: computed again by none of these workers, and stored unchecked
  // (the third copy decides, as BOINC's quorum does).
  std::unordered_map<std::uint64_t, std::vector<std::string>> excluded;
  std::uint64_t verified = 0;    // jobs whose copies matched
  std::uint64_t mismatches = 0;  // jobs whose copies differed
};

struct Scheduler::Worker {
  protocol::WorkerInfo info;
  std::uint32_t announced_credits = 0;  // at its first request: it never gets more
  std::uint32_t credits = 0;
  std::uint64_t assigned_total = 0;  // jobs sent to it by this coordinator
  std::uint64_t received = 0;        // jobs it says it has received
  double last_seen = 0;
  // Jobs it holds, each with the assignment sent and when it was last sent.
  struct Held {
    protocol::Assignment assignment;
    double first_sent_at = 0;
    double sent_at = 0;  // last (re)sent
    bool adopted = false;  // it had the job before we did (never sent by us: never re-sent)
  };
  std::map<std::pair<std::string, std::uint64_t>, Held> holding;
  RateMeter rate;  // points it stored
  std::uint64_t stored_batches = 0;  // batches of its that stored points: what it has shown
  std::set<std::string> specs;       // sweeps its last request said it has the spec of
  double last_progress = -1e300;     // when it last stored points (never: a job's first lease only)
};

// What CheckBatch keeps of a batch: the rows to store, by cell, and what they count as.
struct Scheduler::Checked {
  std::vector<std::uint32_t> rows;  // kept rows of the unpacked batch, in order
  std::vector<store::CellRun> runs;
  std::uint32_t points = 0;
  std::uint32_t failed = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t malformed = 0;
  std::vector<store::SearchRow> searches;
};

}  // namespace hopsweep::coordinator
