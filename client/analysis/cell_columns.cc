#include "client/analysis/cell_columns.h"

#include <algorithm>
#include <array>
#include <cstdlib>

#include "client/output/number_text.h"

namespace hopsweep::analysis {
namespace {

std::string NumberText(double v) { return client::NumberText("%.10g", v); }

}  // namespace

const std::vector<const model::ParamField*>& CellFields() {
  static const std::vector<const model::ParamField*> fields = [] {
    std::vector<const model::ParamField*> out;
    for (const model::ParamField& f : model::ParamFields()) {
      if (f.per_cell) out.push_back(&f);
    }
    return out;
  }();
  return fields;
}

const std::vector<std::string>& CellColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const model::ParamField* f : CellFields()) out.emplace_back(f->name);
    return out;
  }();
  return names;
}

const model::ParamField* FindCellField(std::string_view name) {
  const model::ParamField* f = model::FindParamField(name);
  return f && f->per_cell ? f : nullptr;
}

std::vector<std::string> RobotColumns() {
  // The touchdown mode and the solver's settings are how a cell was computed, not what it is.
  constexpr std::array<std::string_view, 5> kNotRobot = {"touchdown", "rtol", "gait_tol", "integrator", "method"};
  std::vector<std::string> out;
  for (const std::string& c : CellColumns()) {
    if (std::find(kNotRobot.begin(), kNotRobot.end(), c) == kNotRobot.end()) out.push_back(c);
  }
  return out;
}

bool IsMotorColumn(std::string_view name) {
  return name == "km" || name == "ge" || name == "r" || name == "vmax";
}

model::ParamValue CellValue(const CellParams& cell, const model::ParamField& field) {
  return field.get(cell.params, model::GaitParams{cell.apex_height_m, 0.0});
}

std::string CellText(const CellParams& cell, const model::ParamField& field) {
  const model::ParamValue v = CellValue(cell, field);
  if (const double* d = std::get_if<double>(&v)) return NumberText(*d);
  if (const std::string_view* name = std::get_if<std::string_view>(&v)) return std::string(*name);
  return "";
}

std::string CellText(const CellParams& cell, std::string_view column) {
  const model::ParamField* f = FindCellField(column);
  return f ? CellText(cell, *f) : "";
}

std::optional<double> ShownNumber(const CellParams& cell, std::string_view column) {
  const std::optional<double> v = CellNumber(cell, column);
  if (!v) return std::nullopt;
  return std::strtod(NumberText(*v).c_str(), nullptr);
}

std::optional<double> CellNumber(const CellParams& cell, std::string_view column) {
  const model::ParamField* f = FindCellField(column);
  if (!f) return std::nullopt;
  const model::ParamValue v = CellValue(cell, *f);
  if (const double* d = std::get_if<double>(&v)) return *d;
  return std::nullopt;
}

std::string ListingKey(const CellParams& cell) {
  std::string key;
  for (const model::ParamField* f : CellFields()) key += CellText(cell, *f) + "|";
  return key;
}

}  // namespace hopsweep::analysis
