#include "client/netcdf/grid_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>

#include "core/model/param_fields.h"
#include "core/model/validation_error.h"

namespace hopsweep::netcdf {
namespace {

// A parameter's value as a number (NaN for none) or a label.
struct Value {
  double number = std::numeric_limits<double>::quiet_NaN();
  std::string label;
  bool operator==(const Value& o) const {
    return label == o.label && (number == o.number || (std::isnan(number) && std::isnan(o.number)));
  }
};

Value ValueOf(const model::ParamField& field, const spec::Point& point) {
  const model::ParamValue v = field.get(point.params, point.gait);
  Value out;
  if (const double* d = std::get_if<double>(&v)) out.number = *d;
  if (const std::string_view* s = std::get_if<std::string_view>(&v)) out.label = std::string(*s);
  return out;
}

// The parameter a numeric or categorical axis sweeps: its spec key without the table
// ("robot.h" -> h), theta0 by its column name.
const model::ParamField& FieldOf(const spec::Axis& axis) {
  std::string key = axis.name.substr(axis.name.find('.') + 1);
  if (key == "theta0") key = "theta0_deg";
  const model::ParamField* field = model::FindParamField(key);
  if (field == nullptr) throw std::logic_error("spec axis " + axis.name + " names no parameter");
  return *field;
}

// Every parameter that changes along a set axis ([[rows]], motors), as its coordinates.
std::vector<Coordinate> SetCoordinates(const std::vector<spec::Point>& points) {
  std::vector<Coordinate> coordinates;
  for (const model::ParamField& field : model::ParamFields()) {
    std::vector<Value> values;
    for (const spec::Point& p : points) values.push_back(ValueOf(field, p));
    bool varies = false;
    for (const Value& v : values) varies = varies || !(v == values.front());
    if (!varies) continue;
    Coordinate c{std::string(field.name), UdunitsOf(field.unit), {}, {}};
    for (const Value& v : values) {
      if (field.type == model::ParamType::kText) c.labels.push_back(v.label);
      else c.numbers.push_back(v.number);
    }
    coordinates.push_back(std::move(c));
  }
  return coordinates;
}

}  // namespace

std::string UdunitsOf(std::string_view unit) {
  if (unit == "deg") return "degree";
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    if (unit.compare(i, 2, "²") == 0) {  // UTF-8, two bytes
      out += '2';
      ++i;
    } else {
      out += unit[i];
    }
  }
  return out;
}

GridLayout LayoutOf(const spec::SweepSpec& spec) {
  if (spec.optimize) {
    throw model::ValidationError("format", "netcdf",
                                 "csv or jsonl for an adaptive sweep (theta0 = \"optimize\"): its samples form no theta0 grid");
  }
  GridLayout layout;
  layout.points = spec.total_points;
  // Index of point (0, ..., i on axis a, ..., 0): the stride of each axis in mixed radix.
  std::vector<std::uint64_t> strides(spec.axes.size(), 1);
  for (std::size_t a = spec.axes.size(); a-- > 1;) strides[a - 1] = strides[a] * spec.axes[a].size();
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const spec::Axis& axis = spec.axes[a];
    const std::size_t n = axis.size();
    if (n < 2) continue;  // not swept: its parameters are scalars, below
    if (axis.param == spec::AxisParam::kRow || axis.param == spec::AxisParam::kMotor) {
      std::vector<spec::Point> points;
      for (std::size_t i = 0; i < n; ++i) points.push_back(spec::PointAt(spec, i * strides[a]));
      layout.dimensions.push_back({axis.param == spec::AxisParam::kRow ? "cell" : "motor", n, SetCoordinates(points)});
      continue;
    }
    // A numeric axis's values as the spec wrote them (theta0 in degrees: exact for .sel()).
    const model::ParamField& field = FieldOf(axis);
    const std::string name(field.name);
    layout.dimensions.push_back({name, n, {{name, UdunitsOf(field.unit), axis.values, axis.labels}}});
    if (axis.param == spec::AxisParam::kTheta0) layout.line = n;
  }
  // Every other parameter of the model and motor that is the same at every point; a value that
  // is none (no V_max) is left out. A numeric axis changes only its own parameter, so one step
  // along it shows what it changes; a set axis ([[rows]], motors) may repeat a value between
  // neighbours (Table 1's first two rows share m), so every one of its values is looked at.
  std::vector<spec::Point> probes = {spec::PointAt(spec, 0)};
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const spec::Axis& axis = spec.axes[a];
    const bool set = axis.param == spec::AxisParam::kRow || axis.param == spec::AxisParam::kMotor;
    for (std::size_t i = 1; i < (set ? axis.size() : std::min<std::size_t>(axis.size(), 2)); ++i) {
      probes.push_back(spec::PointAt(spec, i * strides[a]));
    }
  }
  for (const model::ParamField& field : model::ParamFields()) {
    if (!field.per_cell && spec.axes.size() > 0 && spec.axes.back().param == spec::AxisParam::kTheta0 &&
        spec.axes.back().size() > 1) {
      continue;  // theta0 swept: a dimension
    }
    const Value first = ValueOf(field, probes.front());
    bool constant = true;
    for (const spec::Point& p : probes) constant = constant && ValueOf(field, p) == first;
    if (!constant || (field.type == model::ParamType::kNumber && std::isnan(first.number))) continue;
    Coordinate c{std::string(field.name), UdunitsOf(field.unit), {}, {}};
    if (field.type == model::ParamType::kText) c.labels.push_back(first.label);
    else c.numbers.push_back(first.number);
    layout.scalars.push_back(std::move(c));
  }
  return layout;
}

}  // namespace hopsweep::netcdf
