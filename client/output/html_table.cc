#include "client/output/html_table.h"

#include <algorithm>
#include <cstdlib>

#include "client/output/html_template.h"
#include "client/output/number_text.h"

namespace hopsweep::client {
namespace {

// Text that is wholly a number, shown like one (the report's rows carry %.10g text, shared with
// its CSVs); anything else as it is.
std::string TextCell(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return text;
  return NumberText(kTableNumberFormat, v);
}

}  // namespace

std::string CellText(const nlohmann::json& cell) {
  if (cell.is_null()) return "";
  if (cell.is_boolean()) return cell.get<bool>() ? "yes" : "no";
  if (cell.is_number_integer() || cell.is_number_unsigned()) return cell.dump();
  if (cell.is_number()) return NumberText(kTableNumberFormat, cell.get<double>());
  if (cell.is_string()) return TextCell(cell.get<std::string>());
  if (cell.is_array()) {
    std::string text;
    for (const auto& item : cell) text += (text.empty() ? "" : ", ") + CellText(item);
    return text;
  }
  return cell.dump();
}

std::string HtmlTable(const std::vector<TableColumn>& columns, const nlohmann::json& rows, const TableOptions& options) {
  TemplateList header;
  for (const TableColumn& c : columns) {
    TemplateData column;
    column.set("name", c.name);
    column.set("header", c.unit.empty() ? c.name : c.name + " (" + c.unit + ")");
    header.push_back(column);
  }
  // A row is the list of its cells' texts ({{#.}}{{.}}{{/.}} in table.mustache): plain strings,
  // not one object per cell, which took ten times longer to build for a 1000-row page.
  TemplateList body;
  const std::size_t end = options.limit == 0 ? rows.size() : std::min(rows.size(), options.offset + options.limit);
  body.reserve(end > options.offset ? end - options.offset : 0);
  for (std::size_t r = options.offset; r < end; ++r) {
    TemplateList cells;
    cells.reserve(rows[r].size());
    for (const auto& cell : rows[r]) {
      const std::string text = CellText(cell);
      cells.emplace_back(text.empty() ? std::string(kNoValue) : text);
    }
    body.emplace_back(cells);
  }
  TemplateData data;
  data.set("has_class", !options.css_class.empty());
  data.set("css_class", options.css_class);
  data.set("columns", header);
  data.set("rows", body);
  return RenderTemplate("table", data);
}

std::string HtmlTable(const std::vector<std::string>& columns, const nlohmann::json& rows, const TableOptions& options) {
  std::vector<TableColumn> typed;
  for (const std::string& name : columns) typed.push_back({name, ""});
  return HtmlTable(typed, rows, options);
}

}  // namespace hopsweep::client
