#include "client/output/result_printer.h"

#include <algorithm>
#include <cstdio>

#include "core/model/enum_names.h"


namespace hopsweep::client {

namespace {
constexpr model::EnumNames<RowFormat, 3> kRowFormats = {{
    {RowFormat::kTable, "table"},
    {RowFormat::kCsv, "csv"},
    {RowFormat::kJson, "json"},
}};
}  // namespace

std::string_view Name(RowFormat format) { return model::NameIn(kRowFormats, format); }
std::optional<RowFormat> ParseRowFormat(std::string_view name) { return model::ParseIn(kRowFormats, name); }

std::string CellText(const nlohmann::ordered_json& cell) {
  if (cell.is_null()) return "";
  if (cell.is_string()) return cell.get<std::string>();
  if (cell.is_number()) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.12g", cell.get<double>());
    return buffer;
  }
  return cell.dump();
}

namespace {
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}
}  // namespace

RowPrinter::RowPrinter(RowFormat format, std::vector<std::string> columns, std::ostream& out)
    : format_(format), columns_(std::move(columns)), out_(out) {
  if (format_ == RowFormat::kCsv) {
    for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
    out_ << "\n";
  } else if (format_ == RowFormat::kJson) {
    out_ << "[";
  }
}

void RowPrinter::Row(const nlohmann::ordered_json& cells) {
  if (format_ == RowFormat::kCsv) {
    for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << CsvField(CellText(cells[i]));
    out_ << "\n";
  } else if (format_ == RowFormat::kJson) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < cells.size() && i < columns_.size(); ++i) object[columns_[i]] = cells[i];
    out_ << (rows_ ? ",\n" : "\n") << object.dump();
  } else {
    std::vector<std::string> texts;
    for (const auto& cell : cells) texts.push_back(CellText(cell));
    table_.push_back(std::move(texts));
  }
  ++rows_;
}

void RowPrinter::Finish() {
  if (format_ == RowFormat::kJson) {
    out_ << (rows_ ? "\n]\n" : "]\n");
    return;
  }
  if (format_ != RowFormat::kTable) return;
  std::vector<std::size_t> width(columns_.size());
  for (std::size_t c = 0; c < columns_.size(); ++c) width[c] = columns_[c].size();
  for (const auto& row : table_) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size() && c < width.size(); ++c) {
      out_ << cells[c] << std::string(width[c] - cells[c].size() + (c + 1 < cells.size() ? 2 : 0), ' ');
    }
    out_ << "\n";
  };
  line(columns_);
  for (const auto& row : table_) line(row);
}

}  // namespace hopsweep::client
