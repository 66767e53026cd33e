#include "client/output/report.h"

#include <algorithm>
#include <cmath>

#include "client/output/number_text.h"

namespace hopsweep::client {
namespace {

std::string FormatNumber(double value) { return NumberText("%.10g", value); }

}  // namespace

void Report::Add(std::string key, std::string label, std::optional<double> value,
                 std::string unit) {
  Field field{std::move(key), std::move(label), std::monostate{}, std::move(unit)};
  if (value && std::isfinite(*value)) field.value = *value;
  fields_.push_back(std::move(field));
}

void Report::AddBool(std::string key, std::string label, bool value) {
  fields_.push_back({std::move(key), std::move(label), value, ""});
}

void Report::AddBool(std::string key, std::string label, std::optional<bool> value) {
  if (value) return AddBool(std::move(key), std::move(label), *value);
  fields_.push_back({std::move(key), std::move(label), std::monostate{}, ""});
}

void Report::AddText(std::string key, std::string label, std::string value) {
  fields_.push_back({std::move(key), std::move(label), std::move(value), ""});
}

void Report::AddList(std::string key, std::string label, std::vector<std::string> values) {
  fields_.push_back({std::move(key), std::move(label), std::move(values), ""});
}

nlohmann::ordered_json Report::ToJson() const {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const Field& f : fields_) {
    std::visit([&](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::monostate>) json[f.key] = nullptr;
      else json[f.key] = v;
    }, f.value);
  }
  return json;
}

std::string Report::ToTable() const {
  std::size_t width = 0;
  for (const Field& f : fields_) width = std::max(width, f.label.size());
  std::string out;
  for (const Field& f : fields_) {
    std::string value = std::visit([](const auto& v) -> std::string {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::monostate>) return "-";
      else if constexpr (std::is_same_v<T, double>) return FormatNumber(v);
      else if constexpr (std::is_same_v<T, bool>) return v ? "yes" : "no";
      else if constexpr (std::is_same_v<T, std::string>) return v;
      else {
        std::string joined;
        for (const std::string& s : v) joined += (joined.empty() ? "" : ", ") + s;
        return joined.empty() ? "none" : joined;
      }
    }, f.value);
    out += f.label + std::string(width + 2 - f.label.size(), ' ') + value;
    if (!f.unit.empty() && !std::holds_alternative<std::monostate>(f.value)) out += " " + f.unit;
    out += "\n";
  }
  return out;
}

}  // namespace hopsweep::client
