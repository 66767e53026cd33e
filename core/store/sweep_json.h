#pragma once

#include <nlohmann/json.hpp>

#include "core/protocol/control_bodies.h"
#include "core/store/results_store.h"

// JSON forms of stored sweeps and query cells, shared by the coordinator's control replies and
// the CLI's direct --db reads so both print the same thing.

namespace hopsweep::store {

// A stored sweep as the list reply's typed record, and that record's JSON (its one codec:
// core/protocol/control_bodies.h).
protocol::SweepSummary SummaryOf(const SweepRow& sweep, const SweepCounts& counts);
nlohmann::ordered_json SweepToJson(const SweepRow& sweep, const SweepCounts& counts);
nlohmann::ordered_json CellToJson(const ResultsStore::Cell& cell);

}  // namespace hopsweep::store
