#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/protocol/sample_block.h"
#include "core/protocol/states.h"

// What travels between hopsweep's processes, as plain structs: the one in-memory form of every
// message, used by the worker, the coordinator and the client alike. idl/wire.h converts each to
// and from its generated DDS type, and is the only place that does. Angles are radians here.

namespace hopsweep::protocol {

// Who a worker is, as it says in every work request and result batch.
struct WorkerInfo {
  std::string id;             // unique per worker process (host-pid-random by default)
  std::string host;
  std::string build_version;  // hopsweep's version and git commit
  std::uint32_t threads = 1;  // compute threads, >= 1

  bool operator==(const WorkerInfo&) const = default;
};

// One attempt at one job of a sweep.
struct JobRef {
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;

  bool operator==(const JobRef&) const = default;
  auto operator<=>(const JobRef&) const = default;
};

// Worker -> coordinator, periodically and whenever a job finishes: "I can take `credits` more
// jobs". received_jobs lets the coordinator discount assignments still in flight. Every request
// is also a heartbeat for the jobs the worker holds (queued or running): their leases are
// renewed while it is alive, so a job longer than the lease is not re-issued. A stopping worker
// hands back the queued jobs it will not run (released), so they are re-issued at once. A worker
// restarted after a crash names the job its crashed thread was computing (crashed): the only
// evidence against a job besides a failure the worker reports itself (docs/architecture.md).
// Sweeps a work request names as read at most: a worker serves a few sweeps at a time, and any
// other's assignments simply carry their spec.
inline constexpr std::size_t kMaxNamedSpecs = 64;

struct WorkRequest {
  WorkerInfo worker;
  std::uint32_t credits = 0;
  std::uint64_t received_jobs = 0;
  std::vector<JobRef> held;
  std::vector<JobRef> released;
  std::vector<JobRef> crashed;
  // Sweeps whose spec this worker has read: their assignments to it leave the spec out (it can
  // be up to 1 MiB, and a sweep has thousands of jobs). At most kMaxNamedSpecs, the latest.
  std::vector<std::string> specs = {};

  bool operator==(const WorkRequest&) const = default;
};

// Coordinator -> one worker: compute the points [begin, end) of a sweep (or the listed ones). With
// drop set: stop computing that attempt and forget it (another holder's results completed it).
struct Assignment {
  std::string worker_id;
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;               // exclusive
  std::vector<std::uint32_t> offsets;  // points of the range to compute (idx - begin); empty = all
  std::string spec_text;               // the sweep spec: the worker decodes the points itself
  std::uint32_t lease_ms = 0;
  bool drop = false;

  bool operator==(const Assignment&) const = default;
};

// What an adaptive search found for one cell (theta0 = "optimize"); its optimum is the
// ResultSample of the same offset with role kOptimum.
struct SearchOutcome {
  std::uint32_t offset = 0;            // idx - begin: the cell
  model::OptimumStatus status = model::OptimumStatus::kNoGait;
  double theta0_opt_rad = 0;
  double theta0_unconstrained_rad = 0;
  std::optional<double> theta0_crit_rad;  // unset: the motor never saturates in the range
  bool motor_constraint_active = false;
  bool on_scan_edge = false;
  std::uint32_t samples = 0;           // samples the search evaluated

  bool operator==(const SearchOutcome&) const = default;
};

// Worker -> coordinator: results of one job, in one or more batches (the last one flagged). The
// samples travel packed (sample_block.h) and are stored as they arrive.
struct ResultBatch {
  WorkerInfo worker;                   // threads is not sent with results (0 here)
  std::uint32_t model_version = 0;     // HOPSWEEP_MODEL_VERSION of the build that computed them
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;
  std::uint64_t begin = 0;
  bool last = false;
  std::vector<std::uint8_t> samples;   // Pack()ed SampleColumns
  std::vector<SearchOutcome> optima;   // adaptive jobs only
  // Written again by its worker (unacknowledged, or to a coordinator that restarted): its points
  // were computed once, so a copy of what is stored is not work done twice.
  bool rewritten = false;

  bool operator==(const ResultBatch&) const = default;
};

// Client -> coordinator.
struct ControlRequest {
  std::string client_id;
  std::string request_id;              // unique per request of a client; a resend repeats it
  ControlCommand command = ControlCommand::kStatus;
  std::string sweep_id;
  std::string argument;                // spec TOML for submit, filter for query

  bool operator==(const ControlRequest&) const = default;
};

// Coordinator -> client; long answers (query) come as numbered chunks, the last flagged.
struct ControlReply {
  std::string client_id;
  std::string request_id;
  bool ok = true;
  std::string error;
  std::uint32_t chunk = 0;
  bool last = true;
  std::string body;                    // JSON

  bool operator==(const ControlReply&) const = default;
};

// Coordinator -> everyone, twice a second per active sweep (and for a few seconds after its end).
struct Progress {
  std::string sweep_id;
  std::string name;
  std::string owner;                   // certificate subject of who submitted it (secured domains)
  SweepState state = SweepState::kRunning;
  std::uint64_t total = 0;
  std::uint64_t done = 0;              // points with a stored result
  std::uint64_t failed = 0;            // of those, without a gait
  std::uint64_t duplicates = 0;        // results for points already stored (harmless)
  std::uint32_t quarantined_jobs = 0;
  std::uint32_t workers_alive = 0;
  double samples_per_s = 0;
  double eta_s = 0;                    // < 0: unknown
  std::string message;
  // Samples of result batches refused because their sender did not hold the job: computed, then
  // computed again by its holder. With duplicates, the samples computed more than once.
  std::uint64_t refused_samples = 0;
  // Samples computed more than once: the duplicates above plus the samples of result batches
  // refused for this sweep (their sender held no attempt of the job, or it was quarantined).
  std::uint64_t recomputed = 0;

  bool operator==(const Progress&) const = default;
};

}  // namespace hopsweep::protocol
