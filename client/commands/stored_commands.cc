#include "client/cli/command_list.h"

#include <array>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "client/cli/dds_options.h"
#include "client/commands/stored_rows.h"
#include "client/commands/stored_sweep.h"
#include "client/output/result_printer.h"

namespace hopsweep::client {
namespace {

// The flags of `query` and `list` as hopsweep-sweeps takes them (client/commands/sweep_commands.cc),
// so that either program parses the same command line.
struct StoredCommand {
  std::string sweep_id;
  std::string where;
  std::string format = "table";
  std::string db;
  DdsOptions dds;  // parsed, used only by hopsweep-sweeps when there is no --db
};

// Without --db the command asks the coordinator: hopsweep-sweeps runs it.
Registered ElsewhereWithoutDb(Registered registered, std::shared_ptr<StoredCommand> c) {
  registered.elsewhere = [c]() -> std::optional<Program> {
    return c->db.empty() ? std::optional<Program>(Program::kSweeps) : std::nullopt;
  };
  return registered;
}

int RunStoredQuery(const StoredCommand& c, std::ostream& out) {
  PrintStoredSamples(c.db, c.sweep_id, c.where, FormatFlag(c.format), out);
  return 0;
}

int RunStoredList(const StoredCommand& c, std::ostream& out) {
  PrintSweeps(StoredSweeps(c.db), FormatFlag(c.format), out);
  return 0;
}

}  // namespace

Registered AddStoredQuery(CLI::App& sub) {
  auto c = std::make_shared<StoredCommand>();
  sub.add_option("id", c->sweep_id, "sweep id")->required();
  sub.add_option("--where", c->where, "filter, e.g. \"model = 'full' and ehat < 6\"");
  sub.add_option("--format", c->format, "table | csv | json");
  sub.add_option("--db", c->db, "read this database directly (no coordinator)");
  AddDdsOptions(sub, c->dds);
  return ElsewhereWithoutDb(Bind(c, RunStoredQuery), c);
}

Registered AddStoredList(CLI::App& sub) {
  auto c = std::make_shared<StoredCommand>();
  sub.add_option("--db", c->db, "read this database directly (no coordinator)");
  sub.add_option("--format", c->format, "table | csv | json");
  AddDdsOptions(sub, c->dds);
  return ElsewhereWithoutDb(Bind(c, RunStoredList), c);
}

}  // namespace hopsweep::client
