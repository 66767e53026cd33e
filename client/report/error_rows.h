#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "client/analysis/error_table.h"
#include "client/output/result_printer.h"

// An analysis::ErrorTable as rows: what `hopsweep errors` prints (table, CSV, JSON) and the
// report shows and writes to errors.csv.

namespace hopsweep::client::report {

// One row per cell: its parameters, optimum, and each formula's theta0 and s.
std::vector<std::string> ErrorColumns(const analysis::ErrorTable& table);
nlohmann::ordered_json ErrorRow(const analysis::ErrorTable& table, const std::vector<analysis::CellOptimum>& optima,
                                std::size_t cell);

// One row per group: its name, cells, and each formula's mean, spread and max |s|.
std::vector<std::string> SummaryColumns(const analysis::ErrorTable& table);
nlohmann::ordered_json SummaryRow(const analysis::ErrorGroup& group);

// Every cell's row; in a table, the summary rows follow (under "summary of s (%) [by BY]:").
void PrintErrors(const analysis::ErrorTable& table, const std::vector<analysis::CellOptimum>& optima,
                 RowFormat format, const std::string& by, std::ostream& out);

}  // namespace hopsweep::client::report
