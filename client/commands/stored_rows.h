#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "client/output/result_printer.h"
#include "core/protocol/control_bodies.h"
#include "core/store/results_store.h"

// A results database read directly (--db), as `query` and `list` print it; the report writes
// the same rows to its samples.csv.

namespace hopsweep::client {

// The stored points of the sweep matching the --where filter `where`, in grid order. Throws
// CommandError for an unknown sweep, store::FilterError for a bad filter.
void PrintStoredSamples(const std::string& db, const std::string& sweep_id, const std::string& where,
                        RowFormat format, std::ostream& out);
// The same from a database already open (and its sweep checked).
void PrintStoredSamples(store::ResultsStore& store, const std::string& sweep_id, const std::string& where,
                        RowFormat format, std::ostream& out);

// Every sweep of the database with its counts, as the coordinator's list reply holds them
// (store::SummaryOf).
std::vector<protocol::SweepSummary> StoredSweeps(const std::string& db);

// `list`'s rows: a list as StoredSweeps or the coordinator's reply holds it.
void PrintSweeps(const std::vector<protocol::SweepSummary>& list, RowFormat format, std::ostream& out);

}  // namespace hopsweep::client
