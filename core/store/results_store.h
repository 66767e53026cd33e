#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <tuple>
#include <unordered_map>
#include <optional>
#include <span>
#include <variant>
#include <string>
#include <vector>

#include "core/model/params.h"
#include "core/model/sample.h"
#include "core/protocol/messages.h"
#include "core/store/db_files.h"
#include "core/store/sqlite.h"

// The results database: one SQLite file (WAL mode) holding sweeps, their cells (the parameters
// of each theta0 line, once) and their samples, one row per result batch with its samples packed
// column by column (core/protocol/sample_block.h). The coordinator is its only writer and writes
// in grouped transactions; readers (the CLI's --db commands, the dashboard, a researcher's sqlite3
// with the hopsweep extension) open it read-only at the same time. Layout: schema.h.
//
// Exactly once: the coordinator writes each point of a sweep once (it drops duplicates before
// they reach the store); a point another sweep already computed, with the same cell key and the
// same theta0, is linked to that sample instead of being computed again.

namespace hopsweep::store {

struct SweepRow {
  std::string id;
  std::string owner;       // certificate subject of who submitted it; empty on an unsecured domain
  std::string request;     // client and request id of the submit, so a resend is answered, not repeated
  std::string name;
  std::string spec_text;
  protocol::SweepState state = protocol::SweepState::kRunning;
  std::uint64_t total = 0;
  std::uint64_t job_size = 0;
  double created_at = 0;   // unix time, s
  double finished_at = 0;  // 0 while running
  std::uint64_t duplicates = 0;       // samples computed again for points already stored
  std::uint64_t refused_samples = 0;  // samples of result batches refused because their sender
                                      // did not hold the job (computed again by its holder)
  std::string message;     // e.g. which jobs were quarantined
};

struct SweepCounts {
  std::uint64_t done = 0;    // points with a stored result
  std::uint64_t failed = 0;  // of those, statuses without a gait (falls, no gait, integrator)
};

// Who computed a batch: one per result message, stored once per worker (provenance table).
struct Provenance {
  std::string worker_id;
  std::string host;
  std::string build_version;
};

// One block's rows of one cell, as the coordinator writes them: the cell's key and parameters
// (inserted into cells the first time) and which rows of the block are its.
struct CellRun {
  std::uint32_t first_row = 0, rows = 0;
  std::uint64_t cell_key = 0;  // spec::CellHash
  model::HopperParams params;
  model::GaitParams gait;      // its apex height; theta0 is each row's own
};

// What the adaptive search of cell idx found (theta0 = "optimize"); the cell's point is the row
// of its block with role optimum. Angles are stored in degrees and read back in radians.
struct SearchRow {
  std::uint64_t idx = 0;
  protocol::SearchOutcome outcome;       // its offset is not stored: idx says which cell
  std::uint32_t stored_evaluations = 0;  // the search's samples stored with it
};

// One result batch, as the coordinator writes it: its rows are new points of the sweep (or
// adaptive evaluations), already checked and rid of duplicates.
struct BlockWrite {
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint64_t begin = 0;               // the job's first idx: a row's idx is begin + offset
  Provenance provenance;
  std::uint32_t model_version = 0;
  std::span<const std::uint8_t> samples;  // Pack()ed, stored as they are
  std::vector<CellRun> runs;             // cover every row, in row order
  std::uint32_t rows = 0;
  std::uint32_t points = 0;              // rows that are points (not a search's other samples)
  std::uint32_t failed = 0;              // of those, without a gait
  std::vector<SearchRow> searches;
};

// A point to link to a sample another sweep stored: its idx here, its cell, its angle.
struct WantedPoint {
  std::uint64_t idx = 0;
  std::uint64_t cell_key = 0;
  double theta0_rad = 0;
};

// One computed point in plain form, for tests and tools that write a store without a
// coordinator (Record packs them into blocks, one per job).
struct RecordedSample {
  std::uint64_t idx = 0;
  std::uint64_t cell_key = 0;  // spec::CellHash; 0: computed from params and gait
  model::HopperParams params;
  model::GaitParams gait;
  model::SampleStatus status = model::SampleStatus::kOk;
  std::string message;
  std::vector<double> values;  // model::SampleFields() order
  double wall_time_us = 0;
  protocol::SampleRole role = protocol::SampleRole::kGridPoint;
};

// A cell (a theta0 line) as stored: its parameters, and the key the store gave it.
struct StoredCell {
  std::int64_t id = 0;         // cells.id
  std::uint64_t key = 0;       // spec::CellHash
  model::HopperParams params;
  model::GaitParams gait;      // its apex height; theta0 is each sample's
};

// One stored point of a sweep with its sample's outputs.
struct StoredSample {
  std::uint64_t idx = 0;
  double theta0_deg = 0;
  model::SampleStatus status = model::SampleStatus::kOk;
  std::vector<double> values;  // model::SampleFields() order; NaN where the value is NULL
  protocol::SampleRole role = protocol::SampleRole::kGridPoint;
};

// A design (hopsweep design): its id and spec text (TOML with a [design] table).
struct DesignRow {
  std::string id;
  std::string name;
  std::string spec_text;
  double created_at = 0;
};

struct JobBlock {
  std::int64_t id = 0;
  std::string worker_id;
  protocol::SampleColumns samples;
};

enum class VerifyOutcome : std::uint8_t { kMatch, kMismatch };

struct VerificationRow {
  std::string sweep_id;
  std::uint64_t job = 0;
  VerifyOutcome outcome = VerifyOutcome::kMatch;
  std::string stored_by;   // the workers whose stored copy was compared, comma-separated
  std::string checked_by;  // the worker that computed the check copy
  std::uint64_t differing = 0;  // points whose values differ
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
  // kWrite holds an exclusive lock on PATH.lock for the store's life: a second writer (another
  // coordinator, `hopsweep run` on a live file) is refused, since two would dispatch the same work
  // twice. kRead takes no lock: readers open the file while its writer runs. A writer creates the
  // database, its -wal, -shm and lock 0600 and refuses any of them that is a symbolic link, not a
  // regular file or another user's (db_files.h).
  enum class Access { kWrite, kRead };
  ResultsStore(const std::string& path, Access access);
  ~ResultsStore();  // commits what is still open
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  // Group commit: result writes (RecordBlock, LinkExisting) share one transaction until it is
  // this old, then the next write or CommitIfDue() commits it. 0 (the default) commits every
  // call. A crash loses at most the open group, whose points are then simply recomputed. Sweep
  // rows, states and quarantine are committed at once.
  void SetCommitInterval(double seconds);
  void CommitIfDue();
  void Flush();

  void CreateSweep(const SweepRow& sweep);
  std::vector<SweepRow> Sweeps();
  std::optional<SweepRow> Sweep(const std::string& id);
  void SetState(const std::string& id, protocol::SweepState state, const std::string& message);
  // The sweep whose spec text is exactly `spec_text`: a done one first, else a running one,
  // else none (cancelled and incomplete ones are not answers). design_rows.cc.
  std::optional<SweepRow> SweepWithSpec(const std::string& spec_text);
  // Designs: recorded once (a second record of one id keeps the first), read back by id.
  void RecordDesign(const DesignRow& design);
  std::optional<DesignRow> Design(const std::string& id);
  std::vector<DesignRow> Designs();

  // Writes one result batch (and its searches) in the open group transaction.
  void RecordBlock(const BlockWrite& block);
  void AddDuplicates(const std::string& sweep_id, std::uint64_t n);
  void AddRefusedSamples(const std::string& sweep_id, std::uint64_t n);

  struct BatchOutcome {
    std::uint64_t inserted = 0;
    std::uint64_t duplicates = 0;
  };
  // Plain samples (tests, tools): packed into one block per job (idx / the sweep's job_size);
  // points the sweep already has are counted as duplicates and not written.
  BatchOutcome Record(const std::string& sweep_id, const Provenance& provenance,
                      std::span<const RecordedSample> samples, std::span<const SearchRow> searches = {});

  std::map<std::uint64_t, SearchRow> Searches(const std::string& sweep_id);  // by idx

  // Links each wanted point to a sample of the same cell and theta0 stored for another sweep
  // (grid points only: adaptive searches are not reused); returns how many were linked.
  std::uint64_t LinkExisting(const std::string& sweep_id, std::span<const WantedPoint> points);

  // Whether any sample of this cell (spec::CellHash) is stored: when not, none of its points is.
  bool HasCell(std::uint64_t cell_key);
  // Whether exactly these packed samples are stored as one block of the job from this worker:
  // a batch its worker wrote again after it was stored.
  bool HasBlock(const std::string& sweep_id, std::uint64_t job, std::uint64_t begin, const std::string& worker_id,
                std::span<const std::uint8_t> samples);

  SweepCounts Counts(const std::string& sweep_id);
  // Done points per job, for resuming after a restart.
  std::vector<std::uint32_t> DoneCountsPerJob(const std::string& sweep_id, std::uint64_t job_size,
                                              std::uint64_t job_count);
  // Indices of job `job` (those in [begin, end)) that already have a result, ascending.
  std::vector<std::uint64_t> DoneIndices(const std::string& sweep_id, std::uint64_t job, std::uint64_t begin,
                                         std::uint64_t end);

  // Bytes free on the file system that holds the database; nullopt if it cannot be told.
  std::optional<std::uint64_t> FreeBytes() const;
  const std::string& path() const { return path_; }

  void Quarantine(const std::string& sweep_id, const QuarantinedJob& job);
  std::vector<QuarantinedJob> Quarantined(const std::string& sweep_id);
  // The job is quarantined no more (its points arrived after all, or it is retried); with no
  // job, every job of the sweep.
  void Unquarantine(const std::string& sweep_id, std::optional<std::uint64_t> job = std::nullopt);

  // Verification ([verify], verification.cc). The blocks of one job, each with the worker that
  // computed it, unpacked.
  std::vector<JobBlock> JobBlocks(const std::string& sweep_id, std::uint64_t job);
  // Removes the job's blocks (and its searches, and any link to those blocks): its points are
  // missing again. Returns the points removed.
  std::uint64_t DiscardJob(const std::string& sweep_id, std::uint64_t job, std::uint64_t begin, std::uint64_t end);
  void RecordVerification(const VerificationRow& row);
  std::vector<VerificationRow> Verifications(const std::string& sweep_id);
  // The worker's results are reused by no later sweep; returns how many stored points it
  // computed (in every sweep) and whether it was distrusted already.
  struct DistrustOutcome {
    std::uint64_t points = 0;
    bool already = false;
  };
  DistrustOutcome DistrustWorker(const std::string& worker_id, const std::string& reason);

  // Every stored point of the sweep in grid order, with its cell (the same StoredCell object for
  // consecutive points of one cell), read straight from the blocks: what analysis reads. With
  // `cells`, only the points of those cells (cells.id).
  using SampleVisitor = std::function<void(const StoredCell&, const StoredSample&)>;
  // With `evaluations`, also the other samples of adaptive searches (role kEvaluation), each
  // beside its cell's point.
  void ForEachSample(const std::string& sweep_id, const SampleVisitor& visit,
                     const std::optional<std::vector<std::int64_t>>& cells = std::nullopt, bool evaluations = false);
  // The cells (cells.id) with at least one point of the sweep matching the filter.
  std::vector<std::int64_t> CellsMatching(const std::string& sweep_id, const SqlFilter& filter);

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
  // Opens the group transaction if none is open; Done() commits it if it is due, and leaving
  // the scope without Done() (an exception) rolls the group back.
  class WriteScope {
   public:
    explicit WriteScope(ResultsStore& store);
    ~WriteScope();
    void Done();

   private:
    ResultsStore& store_;
    bool done_ = false;
  };
  enum class StatementKind { kInsertBlock, kInsertBlockCell, kInsertCell, kSelectCell, kInsertSearch, kInsertLink };
  Statement& CachedStatement(StatementKind kind);
  std::int64_t ProvenanceId(const Provenance& provenance);
  std::int64_t CellId(const CellRun& run);
  void RecordSearches(const std::string& sweep_id, std::span<const SearchRow> searches);

  // The writer's lock and its prepared files, taken before the database is opened (none for a reader).
  class WriterLock {
   public:
    WriterLock(const std::string& db_path, Access access);
    ~WriterLock();
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;

   private:
    std::unique_ptr<ExclusiveFileLock> lock_;  // kWrite only
  };
  std::string path_;
  WriterLock lock_;
  Database db_;
  double commit_interval_s_ = 0;
  bool in_transaction_ = false;
  double transaction_opened_at_ = 0;  // steady clock, s
  std::map<StatementKind, Statement> statements_;
  std::string select_sweeps_;  // SELECT of SweepRow's columns (defaults for those the file lacks)
  std::map<std::tuple<std::string, std::string, std::string>, std::int64_t> provenance_ids_;
  // cell key -> cells.id of the cells written lately; cleared when large, so it stays small
  // however many cells a sweep has (consecutive batches share their cells).
  std::unordered_map<std::uint64_t, std::int64_t> cell_ids_;
};

}  // namespace hopsweep::store
