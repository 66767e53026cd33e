#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/protocol/sample_block.h"
#include "core/store/results_store.h"
#include "core/store/sqlite.h"

// Reading stored points back: blocks unpacked (a few kept), cells with their parameters, and a
// walk over one sweep's points in grid order that merges its blocks with its links. Used by the
// store's typed reads and by the sample_rows virtual table; internal to the store.

namespace hopsweep::store {

// A block's rows of one cell.
struct CellRunRef {
  std::uint32_t first = 0, rows = 0;
  std::int64_t cell = 0;  // cells.id
};

struct StoredBlock {
  std::int64_t id = 0;
  std::string sweep_id;
  std::uint64_t job = 0, begin = 0;
  std::int64_t provenance = 0;
  std::int64_t model_version = 0;
  double created_at = 0;
  std::vector<CellRunRef> runs;
  protocol::SampleColumns samples;
  // cells.id of `row`; 0 if no run covers it.
  std::int64_t CellOf(std::size_t row) const;
};

// The runs of a block as stored in blocks.runs, and back.
std::vector<std::uint8_t> EncodeRuns(const std::vector<CellRunRef>& runs);
bool DecodeRuns(std::span<const std::uint8_t> bytes, std::vector<CellRunRef>& runs);

class BlockCache {
 public:
  explicit BlockCache(Database& db) : db_(db) {}
  std::shared_ptr<const StoredBlock> Block(std::int64_t id);
  std::shared_ptr<const StoredCell> Cell(std::int64_t id);
  const Provenance& ProvenanceOf(std::int64_t id);

 private:
  // Least recently used first out, bounded: memory stays flat however many a walk touches.
  template <typename T>
  struct Lru {
    std::size_t capacity;
    std::list<std::int64_t> order;
    std::unordered_map<std::int64_t, std::pair<std::shared_ptr<const T>, std::list<std::int64_t>::iterator>> items;
    std::shared_ptr<const T> Find(std::int64_t id);
    void Put(std::int64_t id, std::shared_ptr<const T> item);
  };
  Database& db_;
  Lru<StoredBlock> blocks_{16, {}, {}};
  Lru<StoredCell> cells_{4096, {}, {}};
  std::unordered_map<std::int64_t, Provenance> provenance_;
};

// One point of a sweep: the block row that answers it and its cell.
struct PointRef {
  std::uint64_t idx = 0;
  std::shared_ptr<const StoredBlock> block;
  std::uint32_t row = 0;
  std::shared_ptr<const StoredCell> cell;
};

// The points of one sweep in idx order; with `cells`, only those of these cells; from `min_idx`
// on (the jobs wholly before it are not opened).
class PointReader {
 public:
  PointReader(Database& db, BlockCache& cache, const std::string& sweep_id,
              std::optional<std::unordered_set<std::int64_t>> cells = std::nullopt, std::uint64_t min_idx = 0,
              bool evaluations = false);
  // The next point, or false at the end.
  bool Next(PointRef& out);

 private:
  bool LoadNextJob();
  bool NextLink(PointRef& out);

  BlockCache& cache_;
  std::optional<std::unordered_set<std::int64_t>> cells_;
  std::uint64_t min_idx_ = 0;
  bool evaluations_ = false;  // also a search's other samples (they share their cell's idx)
  std::vector<std::vector<std::int64_t>> jobs_;  // block ids per job, in job order
  std::size_t next_job_ = 0;
  std::vector<PointRef> job_points_;             // of the job open now, by idx
  std::size_t next_point_ = 0;
  Statement links_;
  std::optional<PointRef> link_;                 // the next link not yet given out
  bool links_done_ = false;
};

// Whether a block row is a point of its sweep (a grid point or an adaptive cell's optimum), not
// one of a search's other samples.
inline bool IsPoint(protocol::SampleRole role) { return role != protocol::SampleRole::kEvaluation; }

}  // namespace hopsweep::store
