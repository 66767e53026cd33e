#include "core/design/evaluation_spec.h"

#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace hopsweep::design {
namespace {

constexpr std::string_view kMotorKeys[] = {"km", "ge", "r", "vmax"};

bool IsMotorParam(std::string_view name) {
  for (std::string_view k : kMotorKeys) {
    if (k == name) return true;
  }
  return false;
}

// The table a motor value goes in: [motor], the one [[motor]], or a new [motor].
toml::table& MotorTable(toml::table& root) {
  if (toml::array* a = root["motor"].as_array()) return *a->get(0)->as_table();  // one value: validated
  if (!root.contains("motor")) root.insert("motor", toml::table{});
  return *root["motor"].as_table();
}

}  // namespace

std::string EvaluationSpecText(const DesignSpec& spec, const std::vector<double>& x) {
  toml::table root = toml::parse(spec.base.text, spec.base.source);
  root.erase("design");
  root.insert_or_assign("description", "a design evaluation (hopsweep design)");
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const std::string& name = spec.variables[i].name;
    toml::table& table = IsMotorParam(name) ? MotorTable(root) : *root["robot"].as_table();
    table.insert_or_assign(name, x[i]);
  }
  std::ostringstream out;
  out << toml::toml_formatter(root);
  const std::string text = out.str();
  // The text must say exactly this design: every value read back bit for bit.
  const spec::SweepSpec back = spec::ParseSpec(text, spec.base.source, {});
  for (std::uint64_t cell = 0; cell < back.total_points; ++cell) {
    const spec::Point p = spec::PointAt(back, cell);
    for (std::size_t i = 0; i < spec.variables.size(); ++i) {
      const model::ParamValue v = spec.variables[i].field->get(p.params, p.gait);
      if (!(std::holds_alternative<double>(v) && std::get<double>(v) == x[i])) {
        throw std::logic_error("design: the evaluation spec does not carry " + spec.variables[i].name + " exactly");
      }
    }
  }
  return text;
}

}  // namespace hopsweep::design
