#include <chrono>

#include "core/store/results_store.h"

// The store's part in designs (docs/design.md): a design's record, and finding an evaluation
// sweep again by its exact spec text, so that no design evaluated once is computed again.

namespace hopsweep::store {
namespace {

DesignRow ReadDesign(const Statement& st) {
  return {st.Text(0), st.Text(1), st.Text(2), st.Double(3)};
}

bool HasDesignsTable(Database& db) {
  // A database written before designs existed has no such table (a reader does not add it).
  Statement st = db.Prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'designs'");
  return st.Step();
}

}  // namespace

std::optional<SweepRow> ResultsStore::SweepWithSpec(const std::string& spec_text) {
  Statement st = db_.Prepare("SELECT id FROM sweeps WHERE spec = ? AND state IN ('done', 'running') "
                             "ORDER BY state = 'done' DESC, created_at LIMIT 1");
  st.Bind(1, spec_text);
  if (!st.Step()) return std::nullopt;
  return Sweep(st.Text(0));
}

void ResultsStore::RecordDesign(const DesignRow& d) {
  Statement st = db_.Prepare("INSERT OR IGNORE INTO designs(id, name, spec, created_at) VALUES(?,?,?,?)");
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  st.Bind(1, d.id).Bind(2, d.name).Bind(3, d.spec_text).Bind(4, d.created_at > 0 ? d.created_at : now);
  st.Run();
  Flush();
}

std::optional<DesignRow> ResultsStore::Design(const std::string& id) {
  if (!HasDesignsTable(db_)) return std::nullopt;
  Statement st = db_.Prepare("SELECT id, name, spec, created_at FROM designs WHERE id = ?");
  st.Bind(1, id);
  if (!st.Step()) return std::nullopt;
  return ReadDesign(st);
}

std::vector<DesignRow> ResultsStore::Designs() {
  std::vector<DesignRow> rows;
  if (!HasDesignsTable(db_)) return rows;
  Statement st = db_.Prepare("SELECT id, name, spec, created_at FROM designs ORDER BY created_at");
  while (st.Step()) rows.push_back(ReadDesign(st));
  return rows;
}

}  // namespace hopsweep::store
