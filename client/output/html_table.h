#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// The one HTML table of the report and the dashboard (assets/table.mustache), and the one way a
// cell is shown in it. Cells are JSON values: what the tables' JSON endpoints and CSVs carry is
// the data; this is only its text.

namespace hopsweep::client {

// Every number in every HTML table: 6 significant digits (the CSVs and JSON keep all of them).
inline constexpr const char* kTableNumberFormat = "%.6g";

// What a table shows for a cell without a value (null, or empty text): never a blank cell.
inline constexpr const char* kNoValue = "–";

// A cell's text: numbers (and text that reads wholly as one) through kTableNumberFormat,
// integers as they are, booleans yes/no, null empty, a list as its items joined by ", ".
std::string CellText(const nlohmann::json& cell);

// A column: its data-col name and its header, "name (unit)" when it has a unit.
struct TableColumn {
  std::string name;
  std::string unit;  // empty: none shown
};

struct TableOptions {
  std::size_t offset = 0;  // rows [offset, offset + limit) are shown; every row when limit is 0
  std::size_t limit = 0;
  std::string css_class;   // e.g. "kv": two-column field/value tables (values left-aligned)
};

// Rows are arrays of cells, one per column; an empty cell shows kNoValue. The table scrolls
// sideways inside its box.
std::string HtmlTable(const std::vector<TableColumn>& columns, const nlohmann::json& rows, const TableOptions& options = {});
// Columns without units, by name.
std::string HtmlTable(const std::vector<std::string>& columns, const nlohmann::json& rows, const TableOptions& options = {});

}  // namespace hopsweep::client
