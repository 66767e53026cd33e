#include "coordinator/store/results_store.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "worker/model/sample_fields.h"

namespace hopsweep::store {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr int kSchemaVersion = 1;

double Now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

using Value = std::variant<double, std::string, std::monostate>;

struct ParamColumn {
  const char* name;
  bool text;
  Value (*get)(const model::HopperParams&, const model::GaitParams&);
};

// clang-format off
const ParamColumn kParamColumns[] = {
  {"model", true, [](const auto& p, const auto&) -> Value { return std::string(model::Name(p.model.kind)); }},
  {"touchdown", true, [](const auto& p, const auto&) -> Value { return std::string(model::Name(p.model.touchdown)); }},
  {"m", false, [](const auto& p, const auto&) -> Value { return p.robot.mass_kg; }},
  {"k", false, [](const auto& p, const auto&) -> Value { return p.robot.stiffness_N_per_m; }},
  {"L", false, [](const auto& p, const auto&) -> Value { return p.robot.leg_length_m; }},
  {"h", false, [](const auto&, const auto& g) -> Value { return g.apex_height_m; }},
  {"theta0_deg", false, [](const auto&, const auto& g) -> Value { return g.touchdown_angle_rad * kRadToDeg; }},
  {"Ib", false, [](const auto& p, const auto&) -> Value { return p.robot.body_inertia_kg_m2; }},
  {"Il", false, [](const auto& p, const auto&) -> Value { return p.robot.leg_inertia_kg_m2; }},
  {"b", false, [](const auto& p, const auto&) -> Value { return p.robot.damping_N_s_per_m; }},
  {"g", false, [](const auto& p, const auto&) -> Value { return p.robot.gravity_m_per_s2; }},
  {"km", false, [](const auto& p, const auto&) -> Value { return p.motor.torque_constant_Nm_per_A; }},
  {"ge", false, [](const auto& p, const auto&) -> Value { return p.motor.transmission_rad_per_m; }},
  {"r", false, [](const auto& p, const auto&) -> Value { return p.motor.resistance_ohm; }},
  {"vmax", false, [](const auto& p, const auto&) -> Value {
     if (p.motor.max_voltage_V) return *p.motor.max_voltage_V;
     return std::monostate{}; }},
  {"rtol", false, [](const auto& p, const auto&) -> Value { return p.solver.rtol; }},
  {"gait_tol", false, [](const auto& p, const auto&) -> Value { return p.solver.gait_tol_rad; }},
  {"integrator", true, [](const auto& p, const auto&) -> Value { return std::string(model::Name(p.solver.integrator)); }},
  {"method", true, [](const auto& p, const auto&) -> Value { return std::string(model::Name(p.solver.method)); }},
};
// clang-format on

const char* kProvenanceColumns[] = {"worker_id", "host", "build_version", "model_version",
                                    "wall_time_us", "created_at"};

std::string SamplesTableSql() {
  std::string sql = "CREATE TABLE IF NOT EXISTS samples(key TEXT PRIMARY KEY";
  for (const ParamColumn& c : kParamColumns) sql += std::string(",") + c.name + (c.text ? " TEXT" : " REAL");
  sql += ",status TEXT NOT NULL,message TEXT";
  for (const model::SampleField& f : model::SampleFields()) sql += "," + std::string(f.name) + " REAL";
  sql += ",worker_id TEXT,host TEXT,build_version TEXT,model_version INTEGER,wall_time_us REAL,"
         "created_at REAL)";
  return sql;
}

std::string InsertSampleSql() {
  std::string names = "key", marks = "?";
  for (const ParamColumn& c : kParamColumns) { names += std::string(",") + c.name; marks += ",?"; }
  names += ",status,message";
  marks += ",?,?";
  for (const model::SampleField& f : model::SampleFields()) { names += "," + std::string(f.name); marks += ",?"; }
  for (const char* c : kProvenanceColumns) { names += std::string(",") + c; marks += ",?"; }
  return "INSERT OR IGNORE INTO samples(" + names + ") VALUES(" + marks + ")";
}

void BindValue(Statement& s, int index, const Value& v) {
  if (const double* d = std::get_if<double>(&v)) s.Bind(index, *d);
  else if (const std::string* t = std::get_if<std::string>(&v)) s.Bind(index, *t);
  else s.BindNull(index);
}

}  // namespace

ResultsStore::ResultsStore(const std::string& path, Access access)
    : db_(path, access == Access::kRead ? Database::Mode::kReadOnly : Database::Mode::kReadWrite) {
  if (access == Access::kRead) return;
  db_.Execute("PRAGMA journal_mode=WAL");
  // NORMAL is durable across process crashes (kill -9) in WAL mode; only an OS crash can lose
  // the last transactions, which the coordinator then recomputes.
  db_.Execute("PRAGMA synchronous=NORMAL");
  db_.Execute("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT)");
  db_.Execute("INSERT OR IGNORE INTO meta VALUES('schema_version','" + std::to_string(kSchemaVersion) + "')");
  db_.Execute("CREATE TABLE IF NOT EXISTS sweeps(id TEXT PRIMARY KEY, name TEXT, spec TEXT, "
              "state TEXT, total INTEGER, job_size INTEGER, created_at REAL, finished_at REAL, "
              "duplicates INTEGER DEFAULT 0, message TEXT)");
  db_.Execute(SamplesTableSql());
  db_.Execute("CREATE TABLE IF NOT EXISTS sweep_points(sweep_id TEXT NOT NULL, idx INTEGER NOT "
              "NULL, key TEXT NOT NULL, PRIMARY KEY(sweep_id, idx)) WITHOUT ROWID");
  db_.Execute("CREATE TABLE IF NOT EXISTS quarantine(sweep_id TEXT, job INTEGER, crashes INTEGER,"
              " error TEXT, PRIMARY KEY(sweep_id, job))");
}

void ResultsStore::CreateSweep(const SweepRow& s) {
  Statement st = db_.Prepare(
      "INSERT INTO sweeps(id,name,spec,state,total,job_size,created_at,finished_at,duplicates,"
      "message) VALUES(?,?,?,?,?,?,?,?,?,?)");
  st.Bind(1, s.id).Bind(2, s.name).Bind(3, s.spec_text).Bind(4, s.state)
      .Bind(5, static_cast<std::int64_t>(s.total)).Bind(6, static_cast<std::int64_t>(s.job_size))
      .Bind(7, s.created_at > 0 ? s.created_at : Now()).Bind(8, s.finished_at)
      .Bind(9, static_cast<std::int64_t>(s.duplicates)).Bind(10, s.message);
  st.Run();
}

namespace {
SweepRow ReadSweep(const Statement& st) {
  SweepRow s;
  s.id = st.Text(0);
  s.name = st.Text(1);
  s.spec_text = st.Text(2);
  s.state = st.Text(3);
  s.total = static_cast<std::uint64_t>(st.Int(4));
  s.job_size = static_cast<std::uint64_t>(st.Int(5));
  s.created_at = st.Double(6);
  s.finished_at = st.Double(7);
  s.duplicates = static_cast<std::uint64_t>(st.Int(8));
  s.message = st.Text(9);
  return s;
}
constexpr const char* kSweepColumns =
    "SELECT id,name,spec,state,total,job_size,created_at,finished_at,duplicates,message FROM sweeps";
}  // namespace

std::vector<SweepRow> ResultsStore::Sweeps() {
  Statement st = db_.Prepare(std::string(kSweepColumns) + " ORDER BY created_at");
  std::vector<SweepRow> rows;
  while (st.Step()) rows.push_back(ReadSweep(st));
  return rows;
}

std::optional<SweepRow> ResultsStore::Sweep(const std::string& id) {
  Statement st = db_.Prepare(std::string(kSweepColumns) + " WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  return ReadSweep(st);
}

void ResultsStore::SetState(const std::string& id, const std::string& state,
                            const std::string& message) {
  Statement st = db_.Prepare("UPDATE sweeps SET state=?, message=?, finished_at=? WHERE id=?");
  st.Bind(1, state).Bind(2, message).Bind(3, state == "running" ? 0.0 : Now()).Bind(4, id);
  st.Run();
}

ResultsStore::BatchOutcome ResultsStore::Record(const std::string& sweep_id,
                                                std::span<const RecordedSample> samples) {
  BatchOutcome outcome;
  Transaction tx(db_);
  Statement insert_sample = db_.Prepare(InsertSampleSql());
  Statement link = db_.Prepare("INSERT OR IGNORE INTO sweep_points(sweep_id, idx, key) VALUES(?,?,?)");
  const double now = Now();
  std::vector<Value> param_values;
  param_values.reserve(std::size(kParamColumns));
  for (const RecordedSample& r : samples) {
    // Strings are bound without copies: r and `param_values` outlive each step.
    int i = 1;
    insert_sample.BindStatic(i++, r.key);
    param_values.clear();
    for (const ParamColumn& c : kParamColumns) param_values.push_back(c.get(r.params, r.gait));
    for (const Value& v : param_values) {
      if (const std::string* t = std::get_if<std::string>(&v)) insert_sample.BindStatic(i++, *t);
      else BindValue(insert_sample, i++, v);
    }
    insert_sample.BindStatic(i, r.status);
    insert_sample.BindStatic(i + 1, r.message);
    i += 2;
    const auto fields = model::SampleFields();
    const bool has_gait = r.status == "ok" || r.status == "motor_saturates";
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const bool known = f < r.values.size() && (has_gait || !fields[f].gait_only);
      if (known) insert_sample.Bind(i++, r.values[f]);
      else insert_sample.BindNull(i++);
    }
    insert_sample.BindStatic(i, r.provenance.worker_id);
    insert_sample.BindStatic(i + 1, r.provenance.host);
    insert_sample.BindStatic(i + 2, r.provenance.build_version);
    insert_sample.Bind(i + 3, static_cast<std::int64_t>(HOPSWEEP_MODEL_VERSION));
    insert_sample.Bind(i + 4, r.provenance.wall_time_us);
    insert_sample.Bind(i + 5, now);
    insert_sample.Run();
    link.BindStatic(1, sweep_id).Bind(2, static_cast<std::int64_t>(r.idx)).BindStatic(3, r.key);
    link.Run();
    if (db_.Changes() == 1) ++outcome.inserted;
    else ++outcome.duplicates;
  }
  if (outcome.duplicates > 0) {
    Statement dup = db_.Prepare("UPDATE sweeps SET duplicates = duplicates + ? WHERE id = ?");
    dup.Bind(1, static_cast<std::int64_t>(outcome.duplicates)).Bind(2, sweep_id);
    dup.Run();
  }
  tx.Commit();
  return outcome;
}

std::uint64_t ResultsStore::LinkExisting(
    const std::string& sweep_id, std::span<const std::pair<std::uint64_t, std::string>> points) {
  std::uint64_t linked = 0;
  Transaction tx(db_);
  Statement link = db_.Prepare(
      "INSERT OR IGNORE INTO sweep_points(sweep_id, idx, key) "
      "SELECT ?, ?, key FROM samples WHERE key = ?");
  for (const auto& [idx, key] : points) {
    link.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(idx)).Bind(3, key);
    link.Run();
    linked += static_cast<std::uint64_t>(db_.Changes());
  }
  tx.Commit();
  return linked;
}

SweepCounts ResultsStore::Counts(const std::string& sweep_id) {
  Statement st = db_.Prepare(
      "SELECT count(*), coalesce(sum(s.status NOT IN ('ok','motor_saturates')),0) FROM "
      "sweep_points p JOIN samples s ON s.key = p.key WHERE p.sweep_id = ?");
  st.Bind(1, sweep_id);
  st.Step();
  return {static_cast<std::uint64_t>(st.Int(0)), static_cast<std::uint64_t>(st.Int(1))};
}

std::vector<std::uint32_t> ResultsStore::DoneCountsPerJob(const std::string& sweep_id,
                                                          std::uint64_t job_size,
                                                          std::uint64_t job_count) {
  std::vector<std::uint32_t> counts(job_count, 0);
  Statement st = db_.Prepare(
      "SELECT idx / ?, count(*) FROM sweep_points WHERE sweep_id = ? GROUP BY idx / ?");
  st.Bind(1, static_cast<std::int64_t>(job_size)).Bind(2, sweep_id)
      .Bind(3, static_cast<std::int64_t>(job_size));
  while (st.Step()) {
    const auto job = static_cast<std::uint64_t>(st.Int(0));
    if (job < job_count) counts[job] = static_cast<std::uint32_t>(st.Int(1));
  }
  return counts;
}

std::vector<std::uint64_t> ResultsStore::DoneIndices(const std::string& sweep_id,
                                                     std::uint64_t begin, std::uint64_t end) {
  Statement st = db_.Prepare(
      "SELECT idx FROM sweep_points WHERE sweep_id = ? AND idx >= ? AND idx < ? ORDER BY idx");
  st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(begin)).Bind(3, static_cast<std::int64_t>(end));
  std::vector<std::uint64_t> done;
  while (st.Step()) done.push_back(static_cast<std::uint64_t>(st.Int(0)));
  return done;
}

void ResultsStore::Quarantine(const std::string& sweep_id, const QuarantinedJob& job) {
  Statement st = db_.Prepare("INSERT OR REPLACE INTO quarantine VALUES(?,?,?,?)");
  st.Bind(1, sweep_id).Bind(2, static_cast<std::int64_t>(job.job))
      .Bind(3, static_cast<std::int64_t>(job.crashes)).Bind(4, job.error);
  st.Run();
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

std::vector<std::string> ResultsStore::QueryColumns() {
  std::vector<std::string> names = {"idx"};
  for (const ParamColumn& c : kParamColumns) names.push_back(c.name);
  names.push_back("status");
  names.push_back("message");
  for (const model::SampleField& f : model::SampleFields()) names.emplace_back(f.name);
  for (const char* c : kProvenanceColumns) names.push_back(c);
  return names;
}

std::size_t ResultsStore::ColumnIndex(const std::string& name) {
  const std::vector<std::string> columns = QueryColumns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("no query column " + name);
  return static_cast<std::size_t>(it - columns.begin());
}

void ResultsStore::Query(const std::string& sweep_id, const SqlFilter& filter,
                         const std::function<void(const std::vector<Cell>&)>& row) {
  std::string columns;
  for (const std::string& c : QueryColumns()) {
    columns += (columns.empty() ? "" : ",") + (c == "idx" ? std::string("p.idx") : "s." + c);
  }
  std::string sql = "SELECT " + columns +
                    " FROM sweep_points p JOIN samples s ON s.key = p.key WHERE p.sweep_id = ?";
  if (!filter.sql.empty()) sql += " AND (" + filter.sql + ")";
  sql += " ORDER BY p.idx";
  Statement st = db_.Prepare(sql);
  st.Bind(1, sweep_id);
  int i = 2;
  for (const auto& v : filter.values) {
    if (const double* d = std::get_if<double>(&v)) st.Bind(i++, *d);
    else st.Bind(i++, std::get<std::string>(v));
  }
  std::vector<Cell> cells;
  while (st.Step()) {
    cells.clear();
    for (int c = 0; c < st.ColumnCount(); ++c) {
      if (st.IsNull(c)) cells.emplace_back(std::nullopt);
      else if (st.IsText(c)) cells.emplace_back(st.Text(c));
      else cells.emplace_back(st.Double(c));
    }
    row(cells);
  }
}

}  // namespace hopsweep::store
