#include "client/commands/stored_rows.h"

#include <ostream>

#include "client/commands/stored_sweep.h"
#include "core/store/sweep_json.h"
#include "core/store/where_filter.h"

namespace hopsweep::client {

void PrintStoredSamples(const std::string& db, const std::string& sweep_id, const std::string& where,
                        RowFormat format, std::ostream& out) {
  store::ResultsStore store(db, store::ResultsStore::Access::kRead);
  RequireSweep(store, db, sweep_id);
  PrintStoredSamples(store, sweep_id, where, format, out);
}

void PrintStoredSamples(store::ResultsStore& store, const std::string& sweep_id, const std::string& where,
                        RowFormat format, std::ostream& out) {
  const store::SqlFilter filter = store::CompileFilter(where, store::ResultsStore::QueryColumns());
  RowPrinter printer(format, store::ResultsStore::QueryColumns(), out);
  store.Query(sweep_id, filter, [&](const std::vector<store::ResultsStore::Cell>& cells) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (const auto& cell : cells) row.push_back(store::CellToJson(cell));
    printer.Row(row);
  });
  printer.Finish();
}

std::vector<protocol::SweepSummary> StoredSweeps(const std::string& db) {
  store::ResultsStore store(db, store::ResultsStore::Access::kRead);
  std::vector<protocol::SweepSummary> list;
  for (const store::SweepRow& s : store.Sweeps()) list.push_back(store::SummaryOf(s, store.Counts(s.id)));
  return list;
}

void PrintSweeps(const std::vector<protocol::SweepSummary>& list, RowFormat format, std::ostream& out) {
  // owner last: the certificate subject of who submitted it, empty on an unsecured domain.
  // recomputed_samples: computed more than once (duplicates + samples of refused batches).
  const std::vector<std::string> columns = {"id", "name", "state", "total", "done", "failed",
                                            "duplicates", "recomputed_samples", "message", "owner"};
  RowPrinter printer(format, columns, out);
  for (const protocol::SweepSummary& summary : list) {
    const protocol::Json sweep = summary;
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (const std::string& c : columns) row.push_back(sweep.at(c));
    printer.Row(row);
  }
  printer.Finish();
}

}  // namespace hopsweep::client
