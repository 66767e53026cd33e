#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

// A command's output as an ordered list of named fields, rendered either as one JSON object
// or as a readable two-column table. Building the list once keeps both renderings in step.

namespace hopsweep::client {

struct Field {
  std::string key;     // JSON key, SI units, angles in degrees
  std::string label;   // table label
  std::variant<std::monostate, double, bool, std::string, std::vector<std::string>> value;
  std::string unit;
};

class Report {
 public:
  void Add(std::string key, std::string label, std::optional<double> value, std::string unit);
  void AddBool(std::string key, std::string label, bool value);
  void AddBool(std::string key, std::string label, std::optional<bool> value);  // nullopt: null
  void AddText(std::string key, std::string label, std::string value);
  void AddList(std::string key, std::string label, std::vector<std::string> values);

  nlohmann::ordered_json ToJson() const;
  std::string ToTable() const;

 private:
  std::vector<Field> fields_;
};

}  // namespace hopsweep::client
