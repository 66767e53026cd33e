#include "client/plot/labels.h"

#include <algorithm>

#include "client/output/number_text.h"

namespace hopsweep::plot {
namespace {

// "h = 0.57 m", "V_max = 48 V", "unlimited motor", "model full": a cell parameter for a legend.
std::string ParamText(const analysis::CellOptimum& o, const std::string& column) {
  const model::ParamField* field = analysis::FindCellField(column);
  if (!field) return column;
  const std::string value = analysis::CellText(o, *field);
  if (column == "vmax" && value.empty()) return "unlimited motor";
  if (field->type == model::ParamType::kText) return column + " " + value;
  return std::string(field->symbol) + " = " + value + (field->unit.empty() ? "" : " " + std::string(field->unit));
}

}  // namespace

std::string FormatNumber(const char* format, double value) { return client::NumberText(format, value); }

const std::vector<std::pair<std::string, std::string>>& NumericAxes() {
  static const std::vector<std::pair<std::string, std::string>> axes = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const model::ParamField* f : analysis::CellFields()) {
      if (f->type != model::ParamType::kNumber) continue;
      out.emplace_back(f->name, std::string(f->axis_title) + (f->unit.empty() ? "" : " (" + std::string(f->unit) + ")"));
    }
    return out;
  }();
  return axes;
}

std::string AxisLabel(const std::string& name) {
  for (const auto& [n, label] : NumericAxes()) if (n == name) return label;
  return name;
}

bool IsTextColumn(const std::string& column) {
  const model::ParamField* field = analysis::FindCellField(column);
  return field && field->type == model::ParamType::kText;
}

std::string CellLabel(const analysis::CellOptimum& o, const std::vector<std::string>& varying) {
  std::string label;
  for (const std::string& col : varying) label += (label.empty() ? "" : ", ") + ParamText(o, col);
  return label.empty() ? "cell" : label;
}

const std::vector<std::string>& SubtitleColumns() {
  static const std::vector<std::string> columns = {"model", "m", "k", "L", "h"};
  return columns;
}

std::string SharedParams(const analysis::CellOptimum& o, const std::vector<std::string>& varying, bool motor) {
  std::string s;
  std::vector<std::string> columns = SubtitleColumns();
  if (motor) columns.insert(columns.end(), {"ge", "vmax"});
  for (const std::string& col : columns) {
    if (std::find(varying.begin(), varying.end(), col) != varying.end()) continue;
    if (analysis::CellText(o, col).empty()) continue;
    s += (s.empty() ? "" : ", ") + ParamText(o, col);
  }
  return s;
}

std::string PanelParams(const analysis::CellOptimum& o, const std::vector<std::string>& panel,
                        const std::vector<std::string>& exclude, bool motor) {
  auto in = [](const std::vector<std::string>& list, const std::string& c) {
    return std::find(list.begin(), list.end(), c) != list.end();
  };
  std::vector<std::string> columns;
  for (const std::string& c : panel) {
    const bool named = in(SubtitleColumns(), c) || (motor && (c == "ge" || c == "vmax"));
    if (!named && !in(exclude, c)) columns.push_back(c);
  }
  return columns.empty() ? "" : CellLabel(o, columns);
}

}  // namespace hopsweep::plot
