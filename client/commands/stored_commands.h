#pragma once

#include <span>

#include "client/cli/command_list.h"

// The commands that only read a results database: `query ID --db DB`, `list --db DB` and
// `export`. What hopsweep-results runs: SQLite and nothing of DDS, so a one-cell query pays for
// no Fast DDS start-up. `query` and `list` without --db ask the coordinator, and are handed to
// hopsweep-sweeps.

namespace hopsweep::client {

Registered AddStoredQuery(CLI::App& subcommand);
Registered AddStoredList(CLI::App& subcommand);
Registered AddExport(CLI::App& subcommand);  // export_command.cc

std::span<const CommandDef> StoredCommands();

}  // namespace hopsweep::client
