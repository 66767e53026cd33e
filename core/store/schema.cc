#include "core/store/schema.h"

#include "core/model/param_fields.h"
#include "core/model/sample_fields.h"

namespace hopsweep::store::schema {
namespace {

// Query columns after the outputs: who computed the sample, with what, and when.
constexpr const char* kProvenanceColumns[] = {"worker_id", "host", "build_version", "model_version",
                                              "wall_time_us", "created_at"};

std::string CellsTableSql() {
  std::string sql = "CREATE TABLE IF NOT EXISTS cells(id INTEGER PRIMARY KEY, cell_key INTEGER NOT NULL UNIQUE";
  for (const model::ParamField& p : model::ParamFields()) {
    if (p.per_cell) sql += "," + std::string(p.name) + (p.type == model::ParamType::kText ? " TEXT" : " REAL");
  }
  return sql + ")";
}

}  // namespace

std::vector<std::string> CreateTables() {
  return {
      "CREATE TABLE IF NOT EXISTS sweeps(id TEXT PRIMARY KEY, name TEXT, spec TEXT, state TEXT, total INTEGER, "
      "job_size INTEGER, created_at REAL, finished_at REAL, duplicates INTEGER DEFAULT 0, message TEXT, "
      "owner TEXT DEFAULT '', request TEXT DEFAULT '', refused_samples INTEGER DEFAULT 0)",
      CellsTableSql(),
      // A filter on the robot's m and k (a cell, a robot) finds its cells through this covering
      // index instead of scanning every cell of every sweep (the sample_rows table's cell
      // constraints: MatchingCells). One index only: each is paid at every new cell's insert.
      "CREATE INDEX IF NOT EXISTS cells_by_robot ON cells(m, k, L, h)",
      "CREATE TABLE IF NOT EXISTS provenance(id INTEGER PRIMARY KEY, worker_id TEXT NOT NULL, "
      "host TEXT NOT NULL, build_version TEXT NOT NULL, UNIQUE(worker_id, host, build_version))",
      // runs: the block's rows by cell, (first row u32, rows u32, cells.id i64) each.
      "CREATE TABLE IF NOT EXISTS blocks(id INTEGER PRIMARY KEY, sweep_id TEXT NOT NULL, job INTEGER NOT NULL, "
      "begin INTEGER NOT NULL, rows INTEGER NOT NULL, points INTEGER NOT NULL, failed INTEGER NOT NULL, "
      "provenance INTEGER, model_version INTEGER, created_at REAL, runs BLOB, samples BLOB)",
      "CREATE INDEX IF NOT EXISTS blocks_of_job ON blocks(sweep_id, job)",
      "CREATE TABLE IF NOT EXISTS block_cells(cell INTEGER NOT NULL, block INTEGER NOT NULL, first INTEGER NOT NULL, "
      "rows INTEGER NOT NULL, PRIMARY KEY(cell, block, first)) WITHOUT ROWID",
      "CREATE TABLE IF NOT EXISTS links(sweep_id TEXT NOT NULL, idx INTEGER NOT NULL, block INTEGER NOT NULL, "
      "row INTEGER NOT NULL, cell INTEGER NOT NULL, failed INTEGER NOT NULL, PRIMARY KEY(sweep_id, idx)) WITHOUT ROWID",
      // Adaptive sweeps (theta0 = "optimize"): each cell's search outcome; its samples are in blocks.
      "CREATE TABLE IF NOT EXISTS searches(sweep_id TEXT NOT NULL, idx INTEGER NOT NULL, "
      "status TEXT, theta0_opt_deg REAL, theta0_unconstrained_deg REAL, theta0_crit_deg REAL, "
      "motor_constraint_active INTEGER, on_scan_edge INTEGER, samples INTEGER, evaluations INTEGER, "
      "PRIMARY KEY(sweep_id, idx)) WITHOUT ROWID",
      "CREATE TABLE IF NOT EXISTS quarantine(sweep_id TEXT, job INTEGER, crashes INTEGER, error TEXT, "
      "PRIMARY KEY(sweep_id, job))",
      // [verify]: each verified job's outcome ('match' or 'mismatch'), who computed the stored
      // copy (workers, comma-separated) and who the check copy; a job recomputed after a mismatch
      // has its row kept.
      "CREATE TABLE IF NOT EXISTS verifications(sweep_id TEXT NOT NULL, job INTEGER NOT NULL, outcome TEXT NOT NULL, "
      "stored_by TEXT NOT NULL, checked_by TEXT NOT NULL, differing INTEGER NOT NULL, created_at REAL, "
      "PRIMARY KEY(sweep_id, job)) WITHOUT ROWID",
      // Workers whose results no later sweep reuses (hopsweep invalidate): their blocks stay with
      // the sweeps that stored them but are never linked again.
      "CREATE TABLE IF NOT EXISTS distrusted(worker_id TEXT PRIMARY KEY, reason TEXT, created_at REAL)",
      // Designs (hopsweep design, docs/design.md): the design spec under its id. Its evaluations
      // are ordinary adaptive sweeps, found again by their spec text.
      "CREATE TABLE IF NOT EXISTS designs(id TEXT PRIMARY KEY, name TEXT, spec TEXT, created_at REAL)",
      "CREATE INDEX IF NOT EXISTS sweeps_by_spec ON sweeps(spec)",
  };
}

std::vector<std::string> AddedColumns(const std::string& table) {
  // Added after schema version 3 was first written: an older file of that version gets them
  // (ALTER TABLE ... ADD COLUMN), and a reader of such a file reads their defaults.
  if (table == "sweeps") return {"refused_samples INTEGER DEFAULT 0"};
  return {};
}

std::vector<std::string> QueryColumns() {
  std::vector<std::string> names = {"idx"};
  for (const model::ParamField& p : model::ParamFields()) names.emplace_back(p.name);
  names.emplace_back("status");
  names.emplace_back("message");
  for (const model::SampleField& f : model::SampleFields()) names.emplace_back(f.name);
  for (const char* c : kProvenanceColumns) names.emplace_back(c);
  return names;
}

}  // namespace hopsweep::store::schema
