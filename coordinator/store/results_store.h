#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <variant>
#include <string>
#include <vector>

#include "coordinator/store/sqlite.h"
#include "worker/model/params.h"

// The results database: one SQLite file (WAL mode) holding sweeps, samples and which grid
// points of which sweep each sample answers. The coordinator is its only writer and writes in
// batched transactions; the CLI reads it directly with --db.
//
// Exactly-once: a sample is stored under its content key (coordinator/spec/point_key.h), and
// a sweep's point (sweep_id, idx) is linked to that key with INSERT OR IGNORE. A second result
// for the same point changes nothing and is counted as a duplicate; a point another sweep
// already computed is linked, not recomputed.

namespace hopsweep::store {

struct SweepRow {
  std::string id;
  std::string name;
  std::string spec_text;
  std::string state;  // "running", "done", "cancelled"
  std::uint64_t total = 0;
  std::uint64_t job_size = 0;
  double created_at = 0;   // unix time, s
  double finished_at = 0;  // 0 while running
  std::uint64_t duplicates = 0;
  std::string message;     // e.g. which jobs were quarantined
};

struct SweepCounts {
  std::uint64_t done = 0;    // points with a stored result
  std::uint64_t failed = 0;  // of those, statuses without a gait (falls, no gait, integrator)
};

struct Provenance {
  std::string worker_id;
  std::string host;
  std::string build_version;
  double wall_time_us = 0;
};

// One computed point, as the coordinator records it: parameters from its own decoding of the
// grid, outputs from the worker.
struct RecordedSample {
  std::uint64_t idx = 0;
  std::string key;
  model::HopperParams params;
  model::GaitParams gait;
  std::string status;
  std::string message;
  std::vector<double> values;  // model::SampleFields() order
  Provenance provenance;
};

struct QuarantinedJob {
  std::uint64_t job = 0;
  std::uint32_t crashes = 0;
  std::string error;
};

// A compiled --where filter: an SQL boolean expression over column names, with its bound values.
struct SqlFilter {
  std::string sql;  // empty: no filter
  std::vector<std::variant<double, std::string>> values;
};

class ResultsStore {
 public:
  enum class Access { kWrite, kRead };
  ResultsStore(const std::string& path, Access access);

  void CreateSweep(const SweepRow& sweep);
  std::vector<SweepRow> Sweeps();
  std::optional<SweepRow> Sweep(const std::string& id);
  void SetState(const std::string& id, const std::string& state, const std::string& message);

  struct BatchOutcome {
    std::uint64_t inserted = 0;
    std::uint64_t duplicates = 0;
  };
  BatchOutcome Record(const std::string& sweep_id, std::span<const RecordedSample> samples);

  // Links every (idx, key) whose key is already stored; returns how many were linked.
  std::uint64_t LinkExisting(const std::string& sweep_id,
                             std::span<const std::pair<std::uint64_t, std::string>> points);

  SweepCounts Counts(const std::string& sweep_id);
  // Done points per job (job = idx / job_size), for resuming after a restart.
  std::vector<std::uint32_t> DoneCountsPerJob(const std::string& sweep_id, std::uint64_t job_size,
                                              std::uint64_t job_count);
  // Indices in [begin, end) that already have a result.
  std::vector<std::uint64_t> DoneIndices(const std::string& sweep_id, std::uint64_t begin,
                                         std::uint64_t end);

  void Quarantine(const std::string& sweep_id, const QuarantinedJob& job);
  std::vector<QuarantinedJob> Quarantined(const std::string& sweep_id);

  // Column names of Query rows, in order: idx, parameters, status, message, outputs, provenance.
  static std::vector<std::string> QueryColumns();
  // Position of a column in QueryColumns(); throws std::out_of_range if there is none.
  static std::size_t ColumnIndex(const std::string& name);
  // Calls `row` for each stored point of the sweep matching the filter, in grid order. Values
  // are strings (text columns) or numbers; nullopt for NULL.
  using Cell = std::optional<std::variant<double, std::string>>;
  void Query(const std::string& sweep_id, const SqlFilter& filter,
             const std::function<void(const std::vector<Cell>&)>& row);

 private:
  Database db_;
};

}  // namespace hopsweep::store
