#include "client/plot/labels.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace hopsweep::plot {
namespace {

// "h = 0.57 m", "V_max = 48 V", "unlimited motor", "model full": a cell parameter for a legend.
std::string ParamText(const std::string& col, const std::string& v) {
  static const std::map<std::string, std::pair<std::string, std::string>> names = {
      {"m", {"m", " kg"}}, {"k", {"k", " N/m"}}, {"L", {"L", " m"}}, {"h", {"h", " m"}},
      {"b", {"b", " N s/m"}}, {"km", {"k#dm#u", " N m/A"}}, {"ge", {"g#de#u", " rad/m"}},
      {"r", {"r", " ohm"}}, {"vmax", {"V#dmax#u", " V"}}, {"g", {"g", " m/s²"}}};
  if (col == "vmax" && v.empty()) return "unlimited motor";
  if (IsTextColumn(col)) return col + " " + v;
  const auto it = names.find(col);
  return it == names.end() ? col + " = " + v : it->second.first + " = " + v + it->second.second;
}

}  // namespace

std::string FormatNumber(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

const std::vector<std::pair<std::string, std::string>>& NumericAxes() {
  static const std::vector<std::pair<std::string, std::string>> axes = {
      {"m", "m (kg)"}, {"k", "k (N/m)"}, {"L", "L (m)"}, {"h", "apex height h (m)"},
      {"Ib", "I#db#u (kg m²)"}, {"Il", "I#dl#u (kg m²)"}, {"b", "b (N s/m)"},
      {"g", "g (m/s²)"}, {"km", "k#dm#u (N m/A)"}, {"ge", "g#de#u (rad/m)"},
      {"r", "r (ohm)"}, {"vmax", "V#dmax#u (V)"}, {"rtol", "rtol"}, {"gait_tol", "gait_tol"}};
  return axes;
}

std::string AxisLabel(const std::string& name) {
  for (const auto& [n, label] : NumericAxes()) if (n == name) return label;
  return name;
}

bool IsTextColumn(const std::string& column) {
  return column == "model" || column == "integrator" || column == "method" || column == "touchdown";
}

std::string CellLabel(const analysis::CellOptimum& o, const std::vector<std::string>& varying) {
  std::string label;
  for (const std::string& col : varying) label += (label.empty() ? "" : ", ") + ParamText(col, o.cell.at(col));
  return label.empty() ? "cell" : label;
}

std::string SharedParams(const analysis::CellOptimum& o, const std::vector<std::string>& varying, bool motor) {
  std::string s;
  std::vector<std::string> columns = {"model", "m", "k", "L", "h"};
  if (motor) columns.insert(columns.end(), {"ge", "vmax"});
  for (const std::string& col : columns) {
    if (std::find(varying.begin(), varying.end(), col) != varying.end()) continue;
    const std::string& v = o.cell.at(col);
    if (v.empty()) continue;
    s += (s.empty() ? "" : ", ") + ParamText(col, v);
  }
  return s;
}

}  // namespace hopsweep::plot
