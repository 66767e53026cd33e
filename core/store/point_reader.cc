#include "core/store/point_reader.h"

#include <algorithm>
#include <cstring>

#include "core/model/param_fields.h"

namespace hopsweep::store {
namespace {

constexpr std::size_t kRunBytes = 16;  // u32 first, u32 rows, i64 cell

model::ParamValue ValueOf(const Statement& st, int column, std::string& text) {
  if (st.IsNull(column)) return std::monostate{};
  if (st.IsText(column)) {
    text = st.Text(column);
    return std::string_view(text);
  }
  return st.Double(column);
}

}  // namespace

std::int64_t StoredBlock::CellOf(std::size_t row) const {
  for (const CellRunRef& r : runs) {
    if (row >= r.first && row < r.first + r.rows) return r.cell;
  }
  return 0;
}

std::vector<std::uint8_t> EncodeRuns(const std::vector<CellRunRef>& runs) {
  std::vector<std::uint8_t> bytes(runs.size() * kRunBytes);
  std::uint8_t* at = bytes.data();
  for (const CellRunRef& r : runs) {
    std::memcpy(at, &r.first, 4);
    std::memcpy(at + 4, &r.rows, 4);
    std::memcpy(at + 8, &r.cell, 8);
    at += kRunBytes;
  }
  return bytes;
}

bool DecodeRuns(std::span<const std::uint8_t> bytes, std::vector<CellRunRef>& runs) {
  if (bytes.size() % kRunBytes != 0) return false;
  runs.resize(bytes.size() / kRunBytes);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::uint8_t* at = bytes.data() + i * kRunBytes;
    std::memcpy(&runs[i].first, at, 4);
    std::memcpy(&runs[i].rows, at + 4, 4);
    std::memcpy(&runs[i].cell, at + 8, 8);
  }
  return true;
}

template <typename T>
std::shared_ptr<const T> BlockCache::Lru<T>::Find(std::int64_t id) {
  auto it = items.find(id);
  if (it == items.end()) return nullptr;
  order.splice(order.end(), order, it->second.second);
  return it->second.first;
}

template <typename T>
void BlockCache::Lru<T>::Put(std::int64_t id, std::shared_ptr<const T> item) {
  if (items.size() >= capacity) {
    items.erase(order.front());
    order.pop_front();
  }
  order.push_back(id);
  items.emplace(id, std::make_pair(std::move(item), std::prev(order.end())));
}

std::shared_ptr<const StoredBlock> BlockCache::Block(std::int64_t id) {
  if (auto found = blocks_.Find(id)) return found;
  Statement st = db_.Prepare(
      "SELECT sweep_id, job, begin, provenance, model_version, created_at, runs, samples FROM blocks WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) throw StoreError("results block " + std::to_string(id) + " is missing");
  auto block = std::make_shared<StoredBlock>();
  block->id = id;
  block->sweep_id = st.Text(0);
  block->job = static_cast<std::uint64_t>(st.Int(1));
  block->begin = static_cast<std::uint64_t>(st.Int(2));
  block->provenance = st.Int(3);
  block->model_version = st.Int(4);
  block->created_at = st.Double(5);
  if (!DecodeRuns(st.Blob(6), block->runs) || !protocol::Unpack(st.Blob(7), block->samples)) {
    throw StoreError("results block " + std::to_string(id) + " is unreadable (written by another build?)");
  }
  blocks_.Put(id, block);
  return block;
}

std::shared_ptr<const StoredCell> BlockCache::Cell(std::int64_t id) {
  if (auto found = cells_.Find(id)) return found;
  std::string columns = "cell_key";
  std::vector<const model::ParamField*> params;
  for (const model::ParamField& p : model::ParamFields()) {
    if (!p.per_cell) continue;
    columns += "," + std::string(p.name);
    params.push_back(&p);
  }
  Statement st = db_.Prepare("SELECT " + columns + " FROM cells WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) throw StoreError("cell " + std::to_string(id) + " is missing");
  auto cell = std::make_shared<StoredCell>();
  cell->id = id;
  cell->key = static_cast<std::uint64_t>(st.Int(0));
  std::string text;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!params[i]->set(ValueOf(st, static_cast<int>(i) + 1, text), cell->params, cell->gait)) {
      throw StoreError("cell " + std::to_string(id) + " has an unreadable " + std::string(params[i]->name) +
                       " (written by another build?)");
    }
  }
  cells_.Put(id, cell);
  return cell;
}

const Provenance& BlockCache::ProvenanceOf(std::int64_t id) {
  auto it = provenance_.find(id);
  if (it != provenance_.end()) return it->second;
  Statement st = db_.Prepare("SELECT worker_id, host, build_version FROM provenance WHERE id = ?");
  st.Bind(1, id);
  Provenance p;
  if (st.Step()) p = {st.Text(0), st.Text(1), st.Text(2)};
  return provenance_.emplace(id, std::move(p)).first->second;
}

PointReader::PointReader(Database& db, BlockCache& cache, const std::string& sweep_id,
                         std::optional<std::unordered_set<std::int64_t>> cells, std::uint64_t min_idx,
                         bool evaluations)
    : cache_(cache),
      cells_(std::move(cells)),
      min_idx_(min_idx),
      evaluations_(evaluations),
      links_(db.Prepare("SELECT idx, block, row, cell FROM links WHERE sweep_id = ? AND idx >= ? ORDER BY idx")) {
  // With a cell filter, only blocks that hold one of the cells are opened at all.
  std::optional<std::unordered_set<std::int64_t>> wanted_blocks;
  if (cells_) {
    wanted_blocks.emplace();
    Statement of_cell = db.Prepare("SELECT block FROM block_cells WHERE cell = ?");
    for (std::int64_t c : *cells_) {
      of_cell.Bind(1, c);
      while (of_cell.Step()) wanted_blocks->insert(of_cell.Int(0));
      of_cell.Reset();
    }
  }
  Statement blocks = db.Prepare("SELECT id, job, begin FROM blocks WHERE sweep_id = ? ORDER BY job, id");
  blocks.Bind(1, sweep_id);
  std::int64_t last_job = -1;
  while (blocks.Step()) {
    const std::int64_t id = blocks.Int(0), job = blocks.Int(1);
    // Jobs are contiguous idx ranges in job order: once a job begins at or before min_idx, every
    // job before it ends before min_idx and holds no point wanted.
    if (static_cast<std::uint64_t>(blocks.Int(2)) <= min_idx_ && job != last_job) jobs_.clear();
    if (wanted_blocks && !wanted_blocks->count(id)) continue;
    if (job != last_job) jobs_.emplace_back();
    jobs_.back().push_back(id);
    last_job = job;
  }
  links_.Bind(1, sweep_id);
  links_.Bind(2, static_cast<std::int64_t>(std::min<std::uint64_t>(min_idx_, INT64_MAX)));
}

bool PointReader::LoadNextJob() {
  job_points_.clear();
  next_point_ = 0;
  while (job_points_.empty() && next_job_ < jobs_.size()) {
    for (std::int64_t id : jobs_[next_job_]) {
      std::shared_ptr<const StoredBlock> block = cache_.Block(id);
      const protocol::SampleColumns& s = block->samples;
      for (const CellRunRef& run : block->runs) {
        if (cells_ && !cells_->count(run.cell)) continue;
        std::shared_ptr<const StoredCell> cell = cache_.Cell(run.cell);
        const std::size_t end = std::min<std::size_t>(run.first + run.rows, s.size());
        for (std::size_t row = run.first; row < end; ++row) {
          if ((!evaluations_ && !IsPoint(s.roles[row])) || block->begin + s.offsets[row] < min_idx_) continue;
          job_points_.push_back({block->begin + s.offsets[row], block, static_cast<std::uint32_t>(row), cell});
        }
      }
    }
    ++next_job_;
    // A job answered by several blocks (a partial re-issue) holds its points in idx order only
    // after merging them.
    std::stable_sort(job_points_.begin(), job_points_.end(),
                     [](const PointRef& a, const PointRef& b) { return a.idx < b.idx; });
  }
  return !job_points_.empty();
}

bool PointReader::NextLink(PointRef& out) {
  while (!links_done_ && !link_) {
    if (!links_.Step()) {
      links_done_ = true;
      break;
    }
    const std::int64_t cell = links_.Int(3);
    if (cells_ && !cells_->count(cell)) continue;
    link_ = PointRef{static_cast<std::uint64_t>(links_.Int(0)), cache_.Block(links_.Int(1)),
                     static_cast<std::uint32_t>(links_.Int(2)), cache_.Cell(cell)};
    if (link_->row >= link_->block->samples.size()) throw StoreError("a link points past its block's rows");
  }
  if (!link_) return false;
  out = *link_;
  return true;
}

bool PointReader::Next(PointRef& out) {
  if (next_point_ >= job_points_.size()) LoadNextJob();
  PointRef link;
  const bool have_link = NextLink(link);
  const bool have_point = next_point_ < job_points_.size();
  if (!have_link && !have_point) return false;
  if (have_point && (!have_link || job_points_[next_point_].idx <= link.idx)) {
    out = job_points_[next_point_++];
  } else {
    out = std::move(link);
    link_.reset();
  }
  return true;
}

}  // namespace hopsweep::store
