#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Prints query rows as a table (aligned columns), CSV (header row, then one line per row) or
// JSON (an array of objects keyed by column). CSV and JSON stream; the table waits for all
// rows to size its columns.

namespace hopsweep::client {

enum class RowFormat { kTable, kCsv, kJson };

// table | csv | json, as every other enum's Name/Parse pair: nullopt for anything else (the
// --format flag's error is the command's: commands/stored_sweep.h, FormatFlag).
std::string_view Name(RowFormat format);
std::optional<RowFormat> ParseRowFormat(std::string_view name);

class RowPrinter {
 public:
  RowPrinter(RowFormat format, std::vector<std::string> columns, std::ostream& out);
  void Row(const nlohmann::ordered_json& cells);  // an array, one cell per column
  void Finish();
  std::size_t rows() const { return rows_; }

 private:
  RowFormat format_;
  std::vector<std::string> columns_;
  std::ostream& out_;
  std::vector<std::vector<std::string>> table_;
  std::size_t rows_ = 0;
};

std::string CellText(const nlohmann::ordered_json& cell);

}  // namespace hopsweep::client
