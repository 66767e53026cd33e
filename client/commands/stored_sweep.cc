#include "client/commands/stored_sweep.h"

#include "client/cli/command_error.h"
#include "core/model/validation_error.h"

namespace hopsweep::client {

void AddStoredSweepOptions(CLI::App& sub, std::string& sweep_id, std::string& db) {
  sub.add_option("id", sweep_id, "sweep id")->required();
  sub.add_option("--db", db, "results database")->required();
}

RowFormat FormatFlag(const std::string& text) {
  const std::optional<RowFormat> format = ParseRowFormat(text);
  if (!format) throw model::ValidationError("format", text, "one of table|csv|json");
  return *format;
}

void RequireDatabase(const std::string& db, const std::string& what) {
  if (db.empty()) throw CommandError(what + " reads the results database: give --db PATH");
}

void RequireSweep(store::ResultsStore& store, const std::string& db, const std::string& sweep_id) {
  if (!store.Sweep(sweep_id)) throw CommandError("unknown sweep id " + sweep_id + " (not in " + db + ")");
}

design::StoredDesign LoadDesign(store::ResultsStore& store, const std::string& id) {
  try {
    return design::LoadStoredDesign(store, id);
  } catch (const std::runtime_error& e) {
    throw CommandError(e.what());
  }
}

}  // namespace hopsweep::client
