#include "core/store/results_store.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/statvfs.h>
#include <sys/file.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <set>
#include <tuple>
#include <unordered_map>

#include "core/model/param_fields.h"
#include "core/model/sample_fields.h"
#include "core/model/units.h"
#include "core/spec/point_key.h"
#include "core/store/db_files.h"
#include "core/store/point_reader.h"
#include "core/store/sample_rows_table.h"
#include "core/store/schema.h"

// The write side of the results database and its bookkeeping reads (counts, done indices, links);
// the analysis reads are in results_queries.cc.

namespace hopsweep::store {
namespace {

// Monotonic, for the group-commit timer: a stepped wall clock must not stall commits.
double Monotonic() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Cells whose ids the writer remembers; consecutive batches share their cells, so a few thousand
// cover the working set and memory stays flat however many cells a sweep has.
constexpr std::size_t kRememberedCells = 8192;

std::int64_t KeyColumn(std::uint64_t key) { return static_cast<std::int64_t>(key); }

std::string InsertCellSql() {
  std::string names = "cell_key", marks = "?";
  for (const model::ParamField& p : model::ParamFields()) {
    if (p.per_cell) {
      names += "," + std::string(p.name);
      marks += ",?";
    }
  }
  return "INSERT OR IGNORE INTO cells(" + names + ") VALUES(" + marks + ")";
}

// Names are the model's static strings, so they are bound without copies.
void BindValue(Statement& s, int index, const model::ParamValue& v) {
  if (const double* d = std::get_if<double>(&v)) s.Bind(index, *d);
  else if (const std::string_view* t = std::get_if<std::string_view>(&v)) s.BindStatic(index, *t);
  else s.BindNull(index);
}

std::set<std::string> SweepsColumns(Database& db) {
  std::set<std::string> have;
  Statement info = db.Prepare("PRAGMA table_info(sweeps)");
  while (info.Step()) have.insert(info.Text(1));
  return have;
}

// The SELECT of SweepRow's columns; a column the file lacks (added since it was written, see
// schema::AddedColumns) reads as its default.
std::string SweepSelect(Database& db) {
  const std::string refused = SweepsColumns(db).count("refused_samples") ? "refused_samples" : "0";
  return "SELECT id,name,spec,state,total,job_size,created_at,finished_at,duplicates,message,owner,request," +
         refused + " FROM sweeps";
}

// Adds the columns a file written before them lacks.
void AddMissingColumns(Database& db) {
  const std::set<std::string> have = SweepsColumns(db);
  for (const std::string& column : schema::AddedColumns("sweeps")) {
    if (!have.count(column.substr(0, column.find(' ')))) db.Execute("ALTER TABLE sweeps ADD COLUMN " + column);
  }
}

SweepRow ReadSweep(const Statement& st) {
  SweepRow s;
  s.id = st.Text(0);
  s.name = st.Text(1);
  s.spec_text = st.Text(2);
  // A state this build does not know reads as done: never scheduled, still listed.
  s.state = protocol::ParseSweepState(st.Text(3)).value_or(protocol::SweepState::kDone);
  s.total = static_cast<std::uint64_t>(st.Int(4));
  s.job_size = static_cast<std::uint64_t>(st.Int(5));
  s.created_at = st.Double(6);
  s.finished_at = st.Double(7);
  s.duplicates = static_cast<std::uint64_t>(st.Int(8));
  s.message = st.Text(9);
  s.owner = st.Text(10);
  s.request = st.Text(11);
  s.refused_samples = static_cast<std::uint64_t>(st.Int(12));
  return s;
}

void CheckSchemaVersion(Database& db, const std::string& path, bool reading) {
  Statement version = db.Prepare("SELECT value FROM meta WHERE key = 'schema_version'");
  if (!version.Step()) throw StoreError(path + " is not a hopsweep results database (no schema version)");
  if (version.Text(0) != std::to_string(schema::kVersion)) {
    throw StoreError(path + " has results schema version " + version.Text(0) + "; this build " +
                     (reading ? "reads" : "writes") + " version " + std::to_string(schema::kVersion) +
                     (reading ? "" : ": give a new --db file"));
  }
}

}  // namespace

ResultsStore::WriterLock::WriterLock(const std::string& db_path, Access access) {
  if (access == Access::kRead) return;
  if (db_path.empty()) throw StoreError("no results database given (an empty --db would be a temporary database)");
  lock_ = std::make_unique<ExclusiveFileLock>(db_path + ".lock");
  if (!lock_->held()) {
    throw StoreError(db_path + " is in use by another writer (process " + lock_->holder() +
                     "): a second coordinator or `hopsweep run` on a live database would dispatch the same work "
                     "twice; readers (query --db, list --db, serve) may open it");
  }
  // Only the lock's holder creates or narrows the files, so two writers never race on them.
  PrepareDatabaseFiles(db_path);
}

ResultsStore::WriterLock::~WriterLock() = default;

ResultsStore::ResultsStore(const std::string& path, Access access)
    : path_(path), lock_(path, access), db_(path, access == Access::kRead ? Database::Mode::kReadOnly : Database::Mode::kReadWrite) {
  RegisterSampleRowsTable(db_.get());
  if (access == Access::kRead) {
    // A reader gets the same clear refusal of another schema as a writer.
    Statement has_meta = db_.Prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
    if (!has_meta.Step()) throw StoreError(path + " is not a hopsweep results database (no meta table)");
    CheckSchemaVersion(db_, path, true);
    select_sweeps_ = SweepSelect(db_);
    return;
  }
  // 64 KiB pages, SQLite's largest (set before the first table; no-op on an existing file): every
  // WAL frame and every page a checkpoint copies is a system call, and the calls, not the bytes,
  // dominate a writer's kernel time; a result batch's ~200 kB block spans 3-4 pages.
  db_.Execute("PRAGMA page_size=65536");
  db_.Execute("PRAGMA journal_mode=WAL");
  // NORMAL is durable across process crashes (kill -9) in WAL mode; only an OS crash can lose
  // the last transactions, which the coordinator then recomputes.
  db_.Execute("PRAGMA synchronous=NORMAL");
  db_.Execute("PRAGMA cache_size=-32768");
  db_.Execute("PRAGMA wal_autocheckpoint=2500");  // pages: a checkpoint per ~160 MB of WAL
  db_.Execute("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT)");
  db_.Execute("INSERT OR IGNORE INTO meta VALUES('schema_version','" + std::to_string(schema::kVersion) + "')");
  CheckSchemaVersion(db_, path, false);
  for (const std::string& sql : schema::CreateTables()) db_.Execute(sql);
  AddMissingColumns(db_);
  select_sweeps_ = SweepSelect(db_);
}

std::optional<std::uint64_t> ResultsStore::FreeBytes() const {
  const std::filesystem::path dir = std::filesystem::absolute(path_).parent_path();
  struct statvfs fs{};
  if (statvfs(dir.c_str(), &fs) != 0) return std::nullopt;
  return static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
}

void ResultsStore::CreateSweep(const SweepRow& s) {
  Statement st = db_.Prepare(
      "INSERT INTO sweeps(id,name,spec,state,total,job_size,created_at,finished_at,duplicates,message,owner,request) "
      "VALUES(?,?,?,?,?,?,?,?,?,?,?,?)");
  st.Bind(1, s.id).Bind(2, s.name).Bind(3, s.spec_text).BindStatic(4, protocol::Name(s.state))
      .Bind(5, static_cast<std::int64_t>(s.total)).Bind(6, static_cast<std::int64_t>(s.job_size))
      .Bind(7, s.created_at > 0 ? s.created_at : Now()).Bind(8, s.finished_at)
      .Bind(9, static_cast<std::int64_t>(s.duplicates)).Bind(10, s.message).Bind(11, s.owner).Bind(12, s.request);
  st.Run();
  Flush();  // visible to other connections (the CLI, pollers) at once
}

std::vector<SweepRow> ResultsStore::Sweeps() {
  Statement st = db_.Prepare(select_sweeps_ + " ORDER BY created_at");
  std::vector<SweepRow> rows;
  while (st.Step()) rows.push_back(ReadSweep(st));
  return rows;
}

std::optional<SweepRow> ResultsStore::Sweep(const std::string& id) {
  Statement st = db_.Prepare(select_sweeps_ + " WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  return ReadSweep(st);
}

void ResultsStore::SetState(const std::string& id, protocol::SweepState state, const std::string& message) {
  Statement st = db_.Prepare("UPDATE sweeps SET state=?, message=?, finished_at=? WHERE id=?");
  st.BindStatic(1, protocol::Name(state)).Bind(2, message)
      .Bind(3, state == protocol::SweepState::kRunning ? 0.0 : Now()).Bind(4, id);
  st.Run();
  Flush();  // visible to other connections (the CLI, pollers) at once
}

ResultsStore::~ResultsStore() {
  try {
    Flush();
  } catch (const StoreError& e) {
    std::fprintf(stderr, "hopsweep: results not committed at close: %s\n", e.what());
  }
}

void ResultsStore::SetCommitInterval(double seconds) { commit_interval_s_ = seconds; }

void ResultsStore::Flush() {
  if (!in_transaction_) return;
  in_transaction_ = false;
  try {
    db_.Execute("COMMIT");
  } catch (const StoreError&) {
    // A failed COMMIT can leave the transaction open: end it, so the next write starts clean
    // (the group's points are computed again), and forget ids that were only in it.
    sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    cell_ids_.clear();
    provenance_ids_.clear();
    throw;
  }
}

void ResultsStore::CommitIfDue() {
  if (in_transaction_ && Monotonic() - transaction_opened_at_ >= commit_interval_s_) Flush();
}

ResultsStore::WriteScope::WriteScope(ResultsStore& store) : store_(store) {
  if (store_.in_transaction_) return;
  store_.db_.Execute("BEGIN IMMEDIATE");
  store_.in_transaction_ = true;
  store_.transaction_opened_at_ = Monotonic();
}

ResultsStore::WriteScope::~WriteScope() {
  if (done_ || !store_.in_transaction_) return;
  // A failed write rolls back the whole open group; its points are recomputed. Cells and
  // provenance rows it created are gone with it, so their cached ids are forgotten too.
  store_.in_transaction_ = false;
  sqlite3_exec(store_.db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
  store_.cell_ids_.clear();
  store_.provenance_ids_.clear();
}

void ResultsStore::WriteScope::Done() {
  done_ = true;
  store_.CommitIfDue();
}

Statement& ResultsStore::CachedStatement(StatementKind kind) {
  auto it = statements_.find(kind);
  if (it != statements_.end()) return it->second;
  std::string sql;
  switch (kind) {
    case StatementKind::kInsertBlock:
      sql = "INSERT INTO blocks(sweep_id,job,begin,rows,points,failed,provenance,model_version,created_at,runs,samples) "
            "VALUES(?,?,?,?,?,?,?,?,?,?,?)";
      break;
    case StatementKind::kInsertBlockCell: sql = "INSERT OR IGNORE INTO block_cells VALUES(?,?,?,?)"; break;
    case StatementKind::kInsertCell: sql = InsertCellSql(); break;
    case StatementKind::kSelectCell: sql = "SELECT id FROM cells WHERE cell_key = ?"; break;
    case StatementKind::kInsertSearch: sql = "INSERT OR IGNORE INTO searches VALUES(?,?,?,?,?,?,?,?,?,?)"; break;
    case StatementKind::kInsertLink: sql = "INSERT OR IGNORE INTO links VALUES(?,?,?,?,?,?)"; break;
  }
  return statements_.emplace(kind, db_.Prepare(sql)).first->second;
}

std::int64_t ResultsStore::ProvenanceId(const Provenance& p) {
  const auto id = std::make_tuple(p.worker_id, p.host, p.build_version);
  if (auto it = provenance_ids_.find(id); it != provenance_ids_.end()) return it->second;
  Statement insert = db_.Prepare(
      "INSERT OR IGNORE INTO provenance(worker_id, host, build_version) VALUES(?,?,?)");
  insert.Bind(1, p.worker_id).Bind(2, p.host).Bind(3, p.build_version);
  insert.Run();
  Statement select = db_.Prepare(
      "SELECT id FROM provenance WHERE worker_id = ? AND host = ? AND build_version = ?");
  select.Bind(1, p.worker_id).Bind(2, p.host).Bind(3, p.build_version);
  select.Step();
  const std::int64_t row = select.Int(0);
  provenance_ids_.emplace(id, row);
  return row;
}

std::int64_t ResultsStore::CellId(const CellRun& run) {
  if (auto it = cell_ids_.find(run.cell_key); it != cell_ids_.end()) return it->second;
  Statement& insert = CachedStatement(StatementKind::kInsertCell);
  insert.Bind(1, KeyColumn(run.cell_key));
  int i = 2;
  for (const model::ParamField& p : model::ParamFields()) {
    if (p.per_cell) BindValue(insert, i++, p.get(run.params, run.gait));
  }
  insert.Run();
  std::int64_t id = 0;
  if (db_.Changes() == 1) {
    id = sqlite3_last_insert_rowid(db_.get());  // a new cell: its id without a second lookup
  } else {
    Statement& select = CachedStatement(StatementKind::kSelectCell);
    select.Bind(1, KeyColumn(run.cell_key));
    select.Step();
    id = select.Int(0);
    select.Reset();
  }
  if (cell_ids_.size() >= kRememberedCells) cell_ids_.clear();
  cell_ids_.emplace(run.cell_key, id);
  return id;
}

void ResultsStore::RecordBlock(const BlockWrite& b) {
  WriteScope scope(*this);
  std::vector<CellRunRef> runs;
  runs.reserve(b.runs.size());
  for (const CellRun& r : b.runs) runs.push_back({r.first_row, r.rows, CellId(r)});
  const std::vector<std::uint8_t> run_bytes = EncodeRuns(runs);
  Statement& insert = CachedStatement(StatementKind::kInsertBlock);
  insert.BindStatic(1, b.sweep_id).Bind(2, static_cast<std::int64_t>(b.job)).Bind(3, static_cast<std::int64_t>(b.begin))
      .Bind(4, static_cast<std::int64_t>(b.rows)).Bind(5, static_cast<std::int64_t>(b.points))
      .Bind(6, static_cast<std::int64_t>(b.failed)).Bind(7, ProvenanceId(b.provenance))
      .Bind(8, static_cast<std::int64_t>(b.model_version)).Bind(9, Now()).BindBlobStatic(10, run_bytes)
      .BindBlobStatic(11, b.samples);
  insert.Run();
  const std::int64_t block = sqlite3_last_insert_rowid(db_.get());
  Statement& cells = CachedStatement(StatementKind::kInsertBlockCell);
  for (const CellRunRef& r : runs) {
    cells.Bind(1, r.cell).Bind(2, block).Bind(3, static_cast<std::int64_t>(r.first)).Bind(4, static_cast<std::int64_t>(r.rows));
    cells.Run();
  }
  if (!b.searches.empty()) RecordSearches(b.sweep_id, b.searches);  // joins this scope's transaction
  scope.Done();
}

void ResultsStore::AddRefusedSamples(const std::string& sweep_id, std::uint64_t n) {
  if (n == 0) return;
  WriteScope scope(*this);
  Statement st = db_.Prepare("UPDATE sweeps SET refused_samples = refused_samples + ? WHERE id = ?");
  st.Bind(1, static_cast<std::int64_t>(n)).Bind(2, sweep_id);
  st.Run();
  scope.Done();
}

void ResultsStore::AddDuplicates(const std::string& sweep_id, std::uint64_t n) {
  if (n == 0) return;
  WriteScope scope(*this);
  Statement dup = db_.Prepare("UPDATE sweeps SET duplicates = duplicates + ? WHERE id = ?");
  dup.Bind(1, static_cast<std::int64_t>(n)).Bind(2, sweep_id);
  dup.Run();
  scope.Done();
}

void ResultsStore::RecordSearches(const std::string& sweep_id, std::span<const SearchRow> searches) {
  WriteScope scope(*this);
  Statement& st = CachedStatement(StatementKind::kInsertSearch);
  for (const SearchRow& r : searches) {
    const protocol::SearchOutcome& o = r.outcome;
    std::optional<double> crit_deg;
    if (o.theta0_crit_rad) crit_deg = model::RadToDeg(*o.theta0_crit_rad);
    st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(r.idx)).BindStatic(3, model::Name(o.status))
        .Bind(4, model::RadToDeg(o.theta0_opt_rad)).Bind(5, model::RadToDeg(o.theta0_unconstrained_rad))
        .Bind(6, crit_deg).Bind(7, static_cast<std::int64_t>(o.motor_constraint_active))
        .Bind(8, static_cast<std::int64_t>(o.on_scan_edge)).Bind(9, static_cast<std::int64_t>(o.samples))
        .Bind(10, static_cast<std::int64_t>(r.stored_evaluations));
    st.Run();
  }
  scope.Done();
}

ResultsStore::BatchOutcome ResultsStore::Record(const std::string& sweep_id, const Provenance& provenance,
                                                std::span<const RecordedSample> samples,
                                                std::span<const SearchRow> searches) {
  const std::optional<SweepRow> sweep = Sweep(sweep_id);
  if (!sweep || sweep->job_size == 0) throw StoreError("Record: unknown sweep " + sweep_id);
  BatchOutcome outcome;
  std::map<std::uint64_t, std::vector<const RecordedSample*>> by_job;
  for (const RecordedSample& s : samples) by_job[s.idx / sweep->job_size].push_back(&s);
  for (auto& [job, rows] : by_job) {
    const std::uint64_t begin = job * sweep->job_size;
    const std::vector<std::uint64_t> done = DoneIndices(sweep_id, job, begin, begin + sweep->job_size);
    std::stable_sort(rows.begin(), rows.end(), [](auto* a, auto* b) { return a->idx < b->idx; });
    protocol::SampleColumns columns;
    columns.Clear(model::SampleFields().size());
    BlockWrite block{sweep_id, job, begin, provenance, HOPSWEEP_MODEL_VERSION, {}, {}, 0, 0, 0, {}};
    std::set<std::uint64_t> taken(done.begin(), done.end());
    for (const RecordedSample* s : rows) {
      const bool point = IsPoint(s->role);
      if (point && !taken.insert(s->idx).second) {
        ++outcome.duplicates;
        continue;
      }
      const std::uint64_t cell_key = s->cell_key != 0 ? s->cell_key : spec::CellHash(s->params, s->gait);
      if (block.runs.empty() || block.runs.back().cell_key != cell_key) {
        block.runs.push_back({static_cast<std::uint32_t>(columns.size()), 0, cell_key, s->params, s->gait});
      }
      ++block.runs.back().rows;
      columns.Append(static_cast<std::uint32_t>(s->idx - begin), s->gait.touchdown_angle_rad, s->status, s->role,
                     static_cast<float>(s->wall_time_us), s->values, s->message);
      if (point) {
        ++block.points;
        if (!model::HasGait(s->status)) ++block.failed;
      }
    }
    if (columns.size() == 0) continue;
    for (const SearchRow& r : searches) {
      if (r.idx / sweep->job_size == job) block.searches.push_back(r);
    }
    const std::vector<std::uint8_t> packed = protocol::Pack(columns);
    block.samples = packed;
    block.rows = static_cast<std::uint32_t>(columns.size());
    outcome.inserted += block.points;
    RecordBlock(block);
  }
  AddDuplicates(sweep_id, outcome.duplicates);
  return outcome;
}

std::uint64_t ResultsStore::LinkExisting(const std::string& sweep_id, std::span<const WantedPoint> points) {
  // Per cell: its stored grid samples by the bits of their angle (the same angle, exactly, is
  // the same point: the cell key covers every other input and the model version).
  WriteScope scope(*this);
  BlockCache cache(db_);
  std::unordered_map<std::uint64_t, std::unordered_map<std::uint64_t, std::pair<std::int64_t, std::uint32_t>>> stored;
  std::unordered_map<std::uint64_t, std::int64_t> cell_of_key;
  // A distrusted worker's blocks (hopsweep invalidate) are never reused.
  Statement blocks_of = db_.Prepare(
      "SELECT bc.block, bc.first, bc.rows FROM block_cells bc JOIN blocks b ON b.id = bc.block "
      "LEFT JOIN provenance p ON p.id = b.provenance WHERE bc.cell = ? "
      "AND coalesce(p.worker_id, '') NOT IN (SELECT worker_id FROM distrusted)");
  auto load = [&](std::uint64_t cell_key) -> std::unordered_map<std::uint64_t, std::pair<std::int64_t, std::uint32_t>>& {
    auto [it, fresh] = stored.try_emplace(cell_key);
    if (!fresh) return it->second;
    Statement& select = CachedStatement(StatementKind::kSelectCell);
    select.Bind(1, KeyColumn(cell_key));
    const bool known = select.Step();
    const std::int64_t cell = known ? select.Int(0) : 0;
    select.Reset();
    if (!known) return it->second;
    cell_of_key[cell_key] = cell;
    blocks_of.Bind(1, cell);
    while (blocks_of.Step()) {
      const auto block = cache.Block(blocks_of.Int(0));
      const auto first = static_cast<std::uint32_t>(blocks_of.Int(1)), rows = static_cast<std::uint32_t>(blocks_of.Int(2));
      for (std::uint32_t row = first; row < first + rows && row < block->samples.size(); ++row) {
        if (block->samples.roles[row] != protocol::SampleRole::kGridPoint) continue;
        it->second.try_emplace(std::bit_cast<std::uint64_t>(block->samples.theta0_rad[row]), block->id, row);
      }
    }
    blocks_of.Reset();
    return it->second;
  };
  std::uint64_t linked = 0;
  Statement& insert = CachedStatement(StatementKind::kInsertLink);
  for (const WantedPoint& p : points) {
    const auto& samples = load(p.cell_key);
    const auto found = samples.find(std::bit_cast<std::uint64_t>(p.theta0_rad));
    if (found == samples.end()) continue;
    const auto block = cache.Block(found->second.first);
    const bool failed = !model::HasGait(block->samples.statuses[found->second.second]);
    insert.BindStatic(1, sweep_id).Bind(2, static_cast<std::int64_t>(p.idx)).Bind(3, found->second.first)
        .Bind(4, static_cast<std::int64_t>(found->second.second)).Bind(5, cell_of_key[p.cell_key])
        .Bind(6, static_cast<std::int64_t>(failed));
    insert.Run();
    linked += static_cast<std::uint64_t>(db_.Changes());
  }
  scope.Done();
  return linked;
}

bool ResultsStore::HasCell(std::uint64_t cell_key) {
  if (cell_ids_.count(cell_key) > 0) return true;
  Statement& select = CachedStatement(StatementKind::kSelectCell);
  select.Bind(1, KeyColumn(cell_key));
  const bool stored = select.Step();
  select.Reset();
  return stored;
}

bool ResultsStore::HasBlock(const std::string& sweep_id, std::uint64_t job, std::uint64_t begin,
                            const std::string& worker_id, std::span<const std::uint8_t> samples) {
  Statement st = db_.Prepare(
      "SELECT 1 FROM blocks b JOIN provenance p ON b.provenance = p.id WHERE b.sweep_id = ? AND b.job = ? "
      "AND b.begin = ? AND p.worker_id = ? AND b.samples = ? LIMIT 1");
  st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job)).Bind(3, static_cast<std::int64_t>(begin))
      .Bind(4, worker_id).BindBlobStatic(5, samples);
  return st.Step();
}

SweepCounts ResultsStore::Counts(const std::string& sweep_id) {
  Statement blocks = db_.Prepare("SELECT coalesce(sum(points),0), coalesce(sum(failed),0) FROM blocks WHERE sweep_id = ?");
  blocks.Bind(1, sweep_id);
  blocks.Step();
  Statement links = db_.Prepare("SELECT count(*), coalesce(sum(failed),0) FROM links WHERE sweep_id = ?");
  links.Bind(1, sweep_id);
  links.Step();
  return {static_cast<std::uint64_t>(blocks.Int(0) + links.Int(0)), static_cast<std::uint64_t>(blocks.Int(1) + links.Int(1))};
}

std::vector<std::uint32_t> ResultsStore::DoneCountsPerJob(const std::string& sweep_id, std::uint64_t job_size,
                                                          std::uint64_t job_count) {
  std::vector<std::uint32_t> counts(job_count, 0);
  Statement blocks = db_.Prepare("SELECT job, sum(points) FROM blocks WHERE sweep_id = ? GROUP BY job");
  blocks.Bind(1, sweep_id);
  while (blocks.Step()) {
    const auto job = static_cast<std::uint64_t>(blocks.Int(0));
    if (job < job_count) counts[job] += static_cast<std::uint32_t>(blocks.Int(1));
  }
  Statement links = db_.Prepare("SELECT idx / ?, count(*) FROM links WHERE sweep_id = ? GROUP BY 1");
  links.Bind(1, static_cast<std::int64_t>(job_size)).Bind(2, sweep_id);
  while (links.Step()) {
    const auto job = static_cast<std::uint64_t>(links.Int(0));
    if (job < job_count) counts[job] += static_cast<std::uint32_t>(links.Int(1));
  }
  return counts;
}

std::vector<std::uint64_t> ResultsStore::DoneIndices(const std::string& sweep_id, std::uint64_t job,
                                                     std::uint64_t begin, std::uint64_t end) {
  std::vector<std::uint64_t> done;
  Statement blocks = db_.Prepare("SELECT begin, samples FROM blocks WHERE sweep_id = ? AND job = ?");
  blocks.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job));
  protocol::SampleColumns columns;
  while (blocks.Step()) {
    if (!protocol::Unpack(blocks.Blob(1), columns)) throw StoreError("a results block of " + sweep_id + " is unreadable");
    const auto block_begin = static_cast<std::uint64_t>(blocks.Int(0));
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (IsPoint(columns.roles[i])) done.push_back(block_begin + columns.offsets[i]);
    }
  }
  Statement links = db_.Prepare("SELECT idx FROM links WHERE sweep_id = ? AND idx >= ? AND idx < ?");
  links.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(begin)).Bind(3, static_cast<std::int64_t>(end));
  while (links.Step()) done.push_back(static_cast<std::uint64_t>(links.Int(0)));
  std::sort(done.begin(), done.end());
  done.erase(std::unique(done.begin(), done.end()), done.end());
  return done;
}

void ResultsStore::Quarantine(const std::string& sweep_id, const QuarantinedJob& job) {
  Statement st = db_.Prepare("INSERT OR REPLACE INTO quarantine VALUES(?,?,?,?)");
  st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job.job))
      .Bind(3, static_cast<std::int64_t>(job.crashes)).Bind(4, job.error);
  st.Run();
  Flush();  // visible to other connections (the CLI, pollers) at once
}

void ResultsStore::Unquarantine(const std::string& sweep_id, std::optional<std::uint64_t> job) {
  Statement st = db_.Prepare(job ? "DELETE FROM quarantine WHERE sweep_id = ? AND job = ?"
                                 : "DELETE FROM quarantine WHERE sweep_id = ?");
  st.Bind(1, sweep_id);
  if (job) st.Bind(2, static_cast<std::int64_t>(*job));
  st.Run();
  Flush();  // visible to other connections (the CLI, pollers) at once
}

std::vector<QuarantinedJob> ResultsStore::Quarantined(const std::string& sweep_id) {
  Statement st = db_.Prepare("SELECT job, crashes, error FROM quarantine WHERE sweep_id = ? ORDER BY job");
  st.Bind(1, sweep_id);
  std::vector<QuarantinedJob> jobs;
  while (st.Step()) {
    jobs.push_back({static_cast<std::uint64_t>(st.Int(0)), static_cast<std::uint32_t>(st.Int(1)), st.Text(2)});
  }
  return jobs;
}

}  // namespace hopsweep::store
