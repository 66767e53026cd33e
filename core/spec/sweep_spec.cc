#include "core/spec/sweep_spec.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/spec/axis_values.h"
#include "core/spec/spec_error.h"
#include "core/model/validation_error.h"
#include "core/model/units.h"

namespace hopsweep::spec {
namespace {

using model::kDegToRad;

struct RobotKey {
  const char* key;
  AxisParam param;
};
// Decoding order of the numeric robot axes (slowest first); theta0 is always last.
constexpr RobotKey kRobotKeys[] = {
    {"m", AxisParam::kMass},          {"k", AxisParam::kStiffness},
    {"L", AxisParam::kLegLength},     {"Ib", AxisParam::kBodyInertia},
    {"Il", AxisParam::kLegInertia},   {"b", AxisParam::kDamping},
    {"g", AxisParam::kGravity},       {"h", AxisParam::kApexHeight},
    {"theta0", AxisParam::kTheta0},
};

int Line(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::string Render(const toml::node& node) {
  std::ostringstream out;
  if (node.is_string()) out << '"' << *node.value<std::string>() << '"';
  else if (node.is_number()) out << *node.value<double>();
  else if (node.is_boolean()) out << (*node.value<bool>() ? "true" : "false");
  else if (node.is_array()) out << "[...]";
  else if (node.is_table()) out << "{...}";
  return out.str();
}

class Parser {
 public:
  Parser(std::string source, const SpecLimits& limits) : source_(std::move(source)), limits_(limits) {}

  [[noreturn]] void Fail(const toml::node& node, const std::string& key,
                         const std::string& reason) const {
    throw SpecError(source_, Line(node), key, Render(node), reason);
  }
  [[noreturn]] void Fail(int line, const std::string& key, const std::string& reason) const {
    throw SpecError(source_, line, key, "", reason);
  }

  void RejectUnknownKeys(const toml::table& table, const std::string& prefix,
                         std::initializer_list<const char*> allowed) const {
    for (auto&& [key, node] : table) {
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || key.str() == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) Fail(node, prefix + std::string(key.str()), "unknown key (allowed: " + list + ")");
    }
  }

  double Number(const toml::node& node, const std::string& key) const {
    if (!node.is_number()) Fail(node, key, "expected a number");
    const double v = *node.value<double>();
    if (!std::isfinite(v)) Fail(node, key, "expected a finite number");
    return v;
  }

  // A TOML boolean only: `stable = 1` or `"true"` is refused, not read as true.
  bool Boolean(const toml::node& node, const std::string& key) const {
    if (!node.is_boolean()) Fail(node, key, "expected true or false");
    return *node.value<bool>();
  }

  std::string String(const toml::node& node, const std::string& key) const {
    if (!node.is_string()) Fail(node, key, "expected a string");
    return *node.value<std::string>();
  }

  // number | [numbers] | {from, to, step} | {linspace = [a, b, n]} | {logspace = [a, b, n]}
  std::vector<double> NumericAxis(const toml::node& node, const std::string& key) const {
    std::vector<double> values;
    if (node.is_number()) {
      values.push_back(Number(node, key));
    } else if (const toml::array* array = node.as_array()) {
      for (const toml::node& item : *array) values.push_back(Number(item, key));
    } else if (const toml::table* table = node.as_table()) {
      values = RangeAxis(*table, node, key);
    } else {
      Fail(node, key, "expected a number, an array of numbers or a range table");
    }
    if (values.empty()) Fail(node, key, "empty axis: give at least one value");
    if (values.size() > limits_.max_axis_values) {
      Fail(node, key, "more than " + std::to_string(limits_.max_axis_values) + " values on one axis");
    }
    return values;
  }

  std::vector<double> RangeAxis(const toml::table& table, const toml::node& node,
                                const std::string& key) const {
    try {
      if (table.contains("linspace") || table.contains("logspace")) {
        RejectUnknownKeys(table, key + ".", {"linspace", "logspace"});
        const bool log = table.contains("logspace");
        const toml::node& spec = *table.get(log ? "logspace" : "linspace");
        const toml::array* a = spec.as_array();
        if (a == nullptr || a->size() != 3) Fail(spec, key, "expected [first, last, count]");
        const double count = Number(*a->get(2), key + ".count");
        return Linspace(Number(*a->get(0), key), Number(*a->get(1), key), count, log,
                        limits_.max_axis_values);
      }
      RejectUnknownKeys(table, key + ".", {"from", "to", "step"});
      for (const char* part : {"from", "to", "step"}) {
        if (!table.contains(part)) Fail(node, key, std::string("range needs '") + part + "'");
      }
      return Steps(Number(*table.get("from"), key + ".from"), Number(*table.get("to"), key + ".to"),
                   Number(*table.get("step"), key + ".step"), limits_.max_axis_values);
    } catch (const AxisError& e) {
      Fail(node, key, e.what());
    }
  }

  std::vector<std::string> Labels(const toml::node& node, const std::string& key,
                                  std::initializer_list<const char*> allowed) const {
    std::vector<std::string> labels;
    auto add = [&](const toml::node& item) {
      const std::string value = String(item, key);
      std::string list;
      bool ok = false;
      for (const char* a : allowed) {
        ok = ok || value == a;
        list += (list.empty() ? "" : "|") + std::string(a);
      }
      if (!ok) Fail(item, key, "expected one of " + list);
      labels.push_back(value);
    };
    if (const toml::array* array = node.as_array()) {
      for (const toml::node& item : *array) add(item);
    } else {
      add(node);
    }
    if (labels.empty()) Fail(node, key, "empty axis: give at least one value");
    return labels;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  SpecLimits limits_;
};

void SetRobot(model::HopperParams& p, model::GaitParams& gait, AxisParam param, double v) {
  model::RobotParams& r = p.robot;
  switch (param) {
    case AxisParam::kMass: r.mass_kg = v; break;
    case AxisParam::kStiffness: r.stiffness_N_per_m = v; break;
    case AxisParam::kLegLength: r.leg_length_m = v; break;
    case AxisParam::kBodyInertia: r.body_inertia_kg_m2 = v; break;
    case AxisParam::kLegInertia: r.leg_inertia_kg_m2 = v; break;
    case AxisParam::kDamping: r.damping_N_s_per_m = v; break;
    case AxisParam::kGravity: r.gravity_m_per_s2 = v; break;
    case AxisParam::kApexHeight: gait.apex_height_m = v; break;
    case AxisParam::kTheta0: gait.touchdown_angle_rad = v * kDegToRad; break;
    default: break;
  }
}

void ApplyAxisValue(const Axis& axis, std::size_t i, model::HopperParams& p,
                    model::GaitParams& gait) {
  switch (axis.param) {
    case AxisParam::kModel:
      p.model.kind = axis.labels[i] == "slip" ? model::ModelKind::kSlip : model::ModelKind::kFull;
      break;
    case AxisParam::kTouchdown:
      p.model.touchdown = axis.labels[i] == "matched" ? model::TouchdownKind::kMatched
                                                      : model::TouchdownKind::kAtRest;
      break;
    case AxisParam::kRow:
      for (const auto& [param, v] : axis.sets[i].numbers) SetRobot(p, gait, param, v);
      break;
    case AxisParam::kMotor: p.motor = axis.sets[i].motor; break;
    default: SetRobot(p, gait, axis.param, axis.values[i]); break;
  }
}

model::MotorParams ParseMotor(const Parser& parser, const toml::table& table,
                              const std::string& key) {
  parser.RejectUnknownKeys(table, key + ".", {"km", "ge", "r", "vmax"});
  model::MotorParams motor;
  if (auto n = table.get("km")) motor.torque_constant_Nm_per_A = parser.Number(*n, key + ".km");
  if (auto n = table.get("ge")) motor.transmission_rad_per_m = parser.Number(*n, key + ".ge");
  if (auto n = table.get("r")) motor.resistance_ohm = parser.Number(*n, key + ".r");
  if (auto n = table.get("vmax")) motor.max_voltage_V = parser.Number(*n, key + ".vmax");
  return motor;
}

void ParseSolver(const Parser& parser, const toml::table& table, model::SolverOptions& solver) {
  parser.RejectUnknownKeys(table, "solver.", {"rtol", "gait_tol", "integrator", "method", "stability"});
  if (auto n = table.get("rtol")) solver.rtol = parser.Number(*n, "solver.rtol");
  if (auto n = table.get("gait_tol")) solver.gait_tol_rad = parser.Number(*n, "solver.gait_tol");
  if (auto n = table.get("integrator")) {
    parser.String(*n, "solver.integrator");  // one value: solvers are not a sweep axis
    const std::string v = parser.Labels(*n, "solver.integrator", {"arkode", "cvode"})[0];
    solver.integrator = v == "arkode" ? model::IntegratorKind::kArkodeErk
                                      : model::IntegratorKind::kCvodeAdams;
  }
  if (auto n = table.get("method")) {
    parser.String(*n, "solver.method");
    const std::string v = parser.Labels(*n, "solver.method", {"newton", "bracketing"})[0];
    solver.method = v == "newton" ? model::GaitMethod::kNewton : model::GaitMethod::kBracketing;
  }
  if (auto n = table.get("stability")) {
    // The apex eigenvalue of every sample (on by default; off saves a third of a sample's cost).
    solver.stability = parser.Boolean(*n, "solver.stability");
  }
}

double ParseVerify(const Parser& parser, const toml::table& table) {
  parser.RejectUnknownKeys(table, "verify.", {"fraction"});
  const toml::node* n = table.get("fraction");
  if (n == nullptr) return 0.0;
  const double fraction = parser.Number(*n, "verify.fraction");
  if (!(fraction >= 0.0 && fraction <= 1.0)) parser.Fail(*n, "verify.fraction", "out of range: 0 to 1");
  return fraction;
}

void ParseOptimize(const Parser& parser, const toml::table& table, AdaptiveTheta0& o) {
  parser.RejectUnknownKeys(table, "optimize.", {"from", "to", "tol", "scan_step", "stable"});
  auto number = [&](const char* key, double& value) {
    if (auto n = table.get(key)) value = parser.Number(*n, std::string("optimize.") + key);
  };
  number("from", o.from_deg);
  number("to", o.to_deg);
  number("tol", o.tol_deg);
  number("scan_step", o.scan_step_deg);
  if (auto n = table.get("stable")) o.stable = parser.Boolean(*n, "optimize.stable");
  auto check = [&](const char* key, bool ok, const std::string& range) {
    if (!ok) parser.Fail(*table.get(key), std::string("optimize.") + key, "out of range: " + range);
  };
  if (table.get("from")) check("from", o.from_deg > 0 && o.from_deg < 80, "0 < from < 80 deg");
  if (table.get("to")) check("to", o.to_deg > o.from_deg && o.to_deg < 80, "from < to < 80 deg");
  if (table.get("tol")) check("tol", o.tol_deg >= 1e-6 && o.tol_deg <= 1, "1e-6 <= tol <= 1 deg");
  if (table.get("scan_step")) {
    check("scan_step", o.scan_step_deg > o.tol_deg && o.scan_step_deg <= o.to_deg - o.from_deg,
          "tol < scan_step <= to - from deg");
  }
}

// [[rows]]: one axis whose values are whole sets of robot parameters.
Axis ParseRows(Parser& parser, const toml::node& n) {
  const toml::array* rows = n.as_array();
  if (rows == nullptr || rows->empty()) parser.Fail(n, "rows", "expected [[rows]] tables");
  Axis axis{AxisParam::kRow, "rows", {}, {}, {}};
  for (const toml::node& row : *rows) {
    const toml::table* t = row.as_table();
    if (t == nullptr) parser.Fail(row, "rows", "expected a table of robot values");
    parser.RejectUnknownKeys(*t, "rows.", {"m", "k", "L", "Ib", "Il", "b", "g", "h"});
    ParamSet set;
    for (const RobotKey& rk : kRobotKeys) {
      if (auto v = t->get(rk.key)) set.numbers.push_back({rk.param, parser.Number(*v, std::string("rows.") + rk.key)});
    }
    axis.sets.push_back(set);
  }
  return axis;
}

// [motor] or [[motor]]: one axis of motors.
Axis ParseMotors(Parser& parser, const toml::node& n) {
  Axis axis{AxisParam::kMotor, "motor", {}, {}, {}};
  if (const toml::table* t = n.as_table()) {
    axis.sets.push_back({{}, ParseMotor(parser, *t, "motor")});
  } else if (const toml::array* a = n.as_array(); a != nullptr && !a->empty()) {
    for (const toml::node& m : *a) {
      if (!m.is_table()) parser.Fail(m, "motor", "expected a table of km, ge, r, vmax");
      axis.sets.push_back({{}, ParseMotor(parser, *m.as_table(), "motor")});
    }
  } else {
    parser.Fail(n, "motor", "expected a [motor] table or [[motor]] tables");
  }
  return axis;
}

// [robot]: an axis per parameter given, or theta0 = "optimize" for an adaptive search.
void ParseRobot(Parser& parser, const toml::node& n, SweepSpec& spec) {
  const toml::table* t = n.as_table();
  if (t == nullptr) parser.Fail(n, "robot", "expected a [robot] table");
  parser.RejectUnknownKeys(*t, "robot.", {"m", "k", "L", "Ib", "Il", "b", "g", "h", "theta0"});
  for (const RobotKey& rk : kRobotKeys) {
    if (auto v = t->get(rk.key)) {
      const std::string key = std::string("robot.") + rk.key;
      if (rk.param == AxisParam::kTheta0 && v->is_string()) {
        if (parser.String(*v, key) != "optimize") {
          parser.Fail(*v, key, "expected angles in deg, or \"optimize\" for an adaptive search");
        }
        spec.optimize = AdaptiveTheta0{};
        continue;
      }
      spec.axes.push_back({rk.param, key, parser.NumericAxis(*v, key), {}, {}});
    }
  }
}

// The axes a spec's checks look at by name.
struct NamedAxes {
  const Axis* theta = nullptr;
  const Axis* height = nullptr;
  const Axis* length = nullptr;
  const Axis* rows = nullptr;
};

NamedAxes FindNamedAxes(const SweepSpec& spec) {
  NamedAxes named;
  for (const Axis& axis : spec.axes) {
    if (axis.param == AxisParam::kTheta0) named.theta = &axis;
    if (axis.param == AxisParam::kApexHeight) named.height = &axis;
    if (axis.param == AxisParam::kLegLength) named.length = &axis;
    if (axis.param == AxisParam::kRow) named.rows = &axis;
  }
  return named;
}

// The grid's first point: every axis at its first value.
std::pair<model::HopperParams, model::GaitParams> FirstPoint(const SweepSpec& spec) {
  model::HopperParams p = spec.base;
  model::GaitParams g = spec.base_gait;
  for (const Axis& a : spec.axes) ApplyAxisValue(a, 0, p, g);
  return {p, g};
}

template <typename FailFn>
std::uint64_t CountPoints(const SweepSpec& spec, const SpecLimits& limits, FailFn fail) {
  std::uint64_t total = 1;
  for (const Axis& axis : spec.axes) {
    const std::uint64_t n = axis.size();
    if (total > limits.max_points / n) {
      fail(0, "(grid)", "has more than the cap of " + std::to_string(limits.max_points) +
                            " points (raise it with --max-points)");
    }
    total *= n;
  }
  if (total > limits.max_points) {
    fail(0, "(grid)", "has " + std::to_string(total) + " points, above the cap of " +
                          std::to_string(limits.max_points) + " (raise it with --max-points)");
  }
  return total;
}

// Every value of every axis, with the other axes at their first value: the model's own
// Validate() names the field and range. theta0 and h are checked on their own (CheckCorners).
template <typename FailFn, typename LineFn>
void CheckAxisValues(const SweepSpec& spec, const NamedAxes& named, FailFn fail, LineFn line_of) {
  // The key to blame is the one that sets the field the model rejected, which need not be the
  // axis being varied (every other axis sits at its first value meanwhile).
  auto key_of = [&](const std::string& field, const Axis& varied) {
    if (field == "rtol" || field == "gait_tol") return "solver." + field;
    if (field == "km" || field == "ge" || field == "r" || field == "vmax") return std::string("motor");
    const std::string robot_key = "robot." + field;
    for (const Axis& a : spec.axes) {
      if (a.name == robot_key) return robot_key;
    }
    if (named.rows) return std::string("rows");
    return varied.name;
  };
  for (const Axis& axis : spec.axes) {
    for (std::size_t i = 0; i < axis.size(); ++i) {
      auto [p, g] = FirstPoint(spec);
      ApplyAxisValue(axis, i, p, g);
      try {
        model::Validate(p);
        // theta0 alone: any h far above the leg isolates its own (0, 80) deg range check.
        model::Validate(p, model::GaitParams{1e6, g.touchdown_angle_rad});
      } catch (const model::ValidationError& e) {
        const std::string key = key_of(e.field(), axis);
        fail(line_of(key), key, e.what());
      }
    }
  }
}

// h > L cos(theta0) must hold at every point; it is monotone in h, L and theta0, so the corner
// (smallest h, longest L, smallest theta0) of each row decides.
template <typename FailFn, typename LineFn>
void CheckCorners(const SweepSpec& spec, const NamedAxes& named, FailFn fail, LineFn line_of) {
  auto min_of = [](const Axis* a, double fallback) {
    double v = fallback;
    if (a) { v = a->values[0]; for (double x : a->values) v = std::min(v, x); }
    return v;
  };
  auto max_of = [](const Axis* a, double fallback) {
    double v = fallback;
    if (a) { v = a->values[0]; for (double x : a->values) v = std::max(v, x); }
    return v;
  };
  const std::size_t row_count = named.rows ? named.rows->size() : 1;
  for (std::size_t r = 0; r < row_count; ++r) {
    auto [p, g] = FirstPoint(spec);
    double h = min_of(named.height, g.apex_height_m);
    double L = max_of(named.length, p.robot.leg_length_m);
    if (named.rows) {
      for (const auto& [param, v] : named.rows->sets[r].numbers) {
        if (param == AxisParam::kApexHeight) h = v;
        if (param == AxisParam::kLegLength) L = v;
      }
    }
    p.robot.leg_length_m = L;
    // An adaptive search starts where flight begins, so only its largest angle must fly.
    const double theta_min = (spec.optimize ? spec.optimize->to_deg : min_of(named.theta, 15.0)) * kDegToRad;
    try {
      model::Validate(p, model::GaitParams{h, theta_min});
    } catch (const model::ValidationError& e) {
      fail(line_of("robot.h"), "robot.h", std::string(e.what()) + " (at the grid corner: smallest h, longest L, smallest theta0)");
    }
  }
}

template <typename FailFn, typename LineFn>
void ValidateAndCount(SweepSpec& spec, const SpecLimits& limits, FailFn fail, LineFn line_of) {
  const NamedAxes named = FindNamedAxes(spec);
  bool rows_have_h = named.rows != nullptr;
  if (named.rows) {
    for (const ParamSet& set : named.rows->sets) {
      bool has = false;
      for (const auto& nv : set.numbers) has = has || nv.first == AxisParam::kApexHeight;
      rows_have_h = rows_have_h && has;
    }
  }
  if (!named.theta && !spec.optimize) {
    fail(0, "robot.theta0", "missing: give the touchdown angles to sweep (deg), or \"optimize\"");
  }
  if (!named.height && !rows_have_h) fail(0, "robot.h", "missing: give the apex height(s), m");
  spec.total_points = CountPoints(spec, limits, fail);
  CheckAxisValues(spec, named, fail, line_of);
  CheckCorners(spec, named, fail, line_of);
}

}  // namespace

SweepSpec ParseSpec(const std::string& text, const std::string& source, const SpecLimits& limits) {
  if (text.size() > kMaxSpecBytes) {
    throw SpecError(source, 0, "(spec)", std::to_string(text.size()) + " bytes",
                    "larger than the " + std::to_string(kMaxSpecBytes) + " bytes any coordinator or worker accepts");
  }
  Parser parser(source, limits);
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw SpecError(source, static_cast<int>(e.source().begin.line), "(syntax)", "",
                    std::string(e.description()));
  }
  parser.RejectUnknownKeys(root, "", {"name", "description", "model", "touchdown", "robot",
                                      "motor", "rows", "solver", "optimize", "verify"});
  SweepSpec spec;
  spec.source = source;
  spec.text = text;
  if (!root.contains("name")) parser.Fail(1, "name", "missing: every sweep needs a name");
  spec.name = parser.String(*root.get("name"), "name");
  if (spec.name.empty() || spec.name.size() > 64) {
    parser.Fail(*root.get("name"), "name", "expected 1 to 64 characters");
  }
  if (auto n = root.get("description")) parser.String(*n, "description");

  if (auto n = root.get("model")) {
    spec.axes.push_back({AxisParam::kModel, "model", {}, parser.Labels(*n, "model", {"slip", "full"}), {}});
  }
  if (auto n = root.get("touchdown")) {
    spec.axes.push_back({AxisParam::kTouchdown, "touchdown", {},
                         parser.Labels(*n, "touchdown", {"matched", "at_rest"}), {}});
  }
  if (auto n = root.get("rows")) spec.axes.push_back(ParseRows(parser, *n));
  if (auto n = root.get("motor")) spec.axes.push_back(ParseMotors(parser, *n));
  if (auto n = root.get("robot")) ParseRobot(parser, *n, spec);
  if (auto n = root.get("optimize")) {
    const toml::table* t = n->as_table();
    if (t == nullptr) parser.Fail(*n, "optimize", "expected an [optimize] table");
    if (!spec.optimize) parser.Fail(*n, "optimize", "given, but robot.theta0 is not \"optimize\"");
    ParseOptimize(parser, *t, *spec.optimize);
  }
  if (spec.optimize) spec.base_gait.touchdown_angle_rad = spec.optimize->from_deg * kDegToRad;
  if (auto n = root.get("solver")) {
    const toml::table* t = n->as_table();
    if (t == nullptr) parser.Fail(*n, "solver", "expected a [solver] table");
    ParseSolver(parser, *t, spec.base.solver);
  }
  if (auto n = root.get("verify")) {
    const toml::table* t = n->as_table();
    if (t == nullptr) parser.Fail(*n, "verify", "expected a [verify] table");
    spec.verify_fraction = ParseVerify(parser, *t);
  }
  if (spec.optimize && spec.optimize->stable && !spec.base.solver.stability) {
    parser.Fail(*root["optimize"]["stable"].node(), "optimize.stable",
                "needs the eigenvalue of every sample: [solver] stability = true (the default)");
  }
  ValidateAndCount(spec, limits, [&](int line, const std::string& key, const std::string& why) {
    parser.Fail(line, key, why);
  }, [&](const std::string& key) {
    // The line of a key, for value errors found while validating points.
    std::string head = key.substr(0, key.find('.'));
    const toml::node* node = root.get(head);
    if (node && key.find('.') != std::string::npos && node->is_table()) {
      if (auto sub = node->as_table()->get(key.substr(key.find('.') + 1))) node = sub;
    }
    return node ? Line(*node) : 0;
  });
  return spec;
}

SweepSpec LoadSpecFile(const std::string& path, const SpecLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw SpecError(path, 0, "(file)", "", "cannot be read");
  }
  std::ifstream in(path);
  std::stringstream text;
  if (!in || !(text << in.rdbuf())) throw SpecError(path, 0, "(file)", "", "cannot be read");
  return ParseSpec(text.str(), path, limits);
}

std::size_t Axis::size() const {
  if (!labels.empty()) return labels.size();
  if (!sets.empty()) return sets.size();
  return values.size();
}

Point PointAt(const SweepSpec& spec, std::uint64_t index) {
  Point point{spec.base, spec.base_gait, 0};
  std::uint64_t rest = index;
  // Decode innermost-first: the last axis is the fastest digit.
  for (std::size_t a = spec.axes.size(); a-- > 0;) {
    const Axis& axis = spec.axes[a];
    const std::uint64_t n = axis.size();
    ApplyAxisValue(axis, static_cast<std::size_t>(rest % n), point.params, point.gait);
    rest /= n;
  }
  point.cell = index / Theta0Count(spec);
  return point;
}

void MoveAlongLine(const SweepSpec& spec, std::uint64_t index, Point& point) {
  const Axis& theta0 = spec.axes.back();
  ApplyAxisValue(theta0, static_cast<std::size_t>(index % theta0.size()), point.params, point.gait);
}

std::uint64_t Theta0Count(const SweepSpec& spec) {
  if (!spec.axes.empty() && spec.axes.back().param == AxisParam::kTheta0) {
    return spec.axes.back().size();
  }
  return 1;
}

}  // namespace hopsweep::spec
