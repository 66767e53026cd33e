#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "client/design/stored_design.h"
#include "client/output/result_printer.h"
#include "core/store/results_store.h"

// The checks every command on a stored sweep makes before it reads: a database is given, and
// it holds the sweep.

namespace hopsweep::client {

// The positional sweep ID and --db DB, both required.
void AddStoredSweepOptions(CLI::App& subcommand, std::string& sweep_id, std::string& db);

// Throws CommandError "WHAT reads the results database: give --db PATH" for an empty `db`.
void RequireDatabase(const std::string& db, const std::string& what);

// --format: table | csv | json; throws ValidationError naming the flag for anything else.
RowFormat FormatFlag(const std::string& text);

// Throws CommandError "unknown sweep id ID (not in DB)" when the store has no such sweep.
void RequireSweep(store::ResultsStore& store, const std::string& db, const std::string& sweep_id);

// The stored design `id` (hopsweep design, docs/design.md), its search replayed; throws
// CommandError when it is not stored or not finished.
design::StoredDesign LoadDesign(store::ResultsStore& store, const std::string& id);

}  // namespace hopsweep::client
