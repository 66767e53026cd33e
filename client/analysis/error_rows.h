#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/analysis/error_table.h"

// An ErrorTable as rows: what `hopsweep errors` prints (table, CSV, JSON) and the
// report shows and writes to errors.csv.

namespace hopsweep::analysis {

// One row per cell: its parameters, optimum, and each formula's theta0 and s.
std::vector<std::string> ErrorColumns(const ErrorTable& table);
nlohmann::ordered_json ErrorRow(const ErrorTable& table, const std::vector<CellOptimum>& optima,
                                std::size_t cell);

// One row per group: its name, cells, and each formula's mean, spread and max |s|.
std::vector<std::string> SummaryColumns(const ErrorTable& table);
nlohmann::ordered_json SummaryRow(const ErrorGroup& group);

}  // namespace hopsweep::analysis
