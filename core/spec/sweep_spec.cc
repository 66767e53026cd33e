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
#include "core/spec/spec_validation.h"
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

// The spec's TOML, refused above kMaxSpecBytes or on a syntax error.
toml::table ParseToml(const std::string& text, const std::string& source) {
  if (text.size() > kMaxSpecBytes) {
    throw SpecError(source, 0, "(spec)", std::to_string(text.size()) + " bytes",
                    "larger than the " + std::to_string(kMaxSpecBytes) + " bytes any coordinator or worker accepts");
  }
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw SpecError(source, static_cast<int>(e.source().begin.line), "(syntax)", "",
                    std::string(e.description()));
  }
}

// The line of a key ("robot.h"), for value errors found while validating points; 0 when unset.
int LineOfKey(const toml::table& root, const std::string& key) {
  std::string head = key.substr(0, key.find('.'));
  const toml::node* node = root.get(head);
  if (node && key.find('.') != std::string::npos && node->is_table()) {
    if (auto sub = node->as_table()->get(key.substr(key.find('.') + 1))) node = sub;
  }
  return node ? Line(*node) : 0;
}

}  // namespace

SweepSpec ParseSpec(const std::string& text, const std::string& source, const SpecLimits& limits) {
  const toml::table root = ParseToml(text, source);
  Parser parser(source, limits);
  if (auto n = root.get("design"); n != nullptr && !limits.design_section) {
    parser.Fail(*n, "design", "a design spec: run it with `hopsweep design SPEC`, not as one sweep");
  }
  if (limits.design_section) {
    parser.RejectUnknownKeys(root, "", {"name", "description", "model", "touchdown", "robot",
                                        "motor", "rows", "solver", "optimize", "verify", "design"});
  } else {
    parser.RejectUnknownKeys(root, "", {"name", "description", "model", "touchdown", "robot",
                                        "motor", "rows", "solver", "optimize", "verify"});
  }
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
  }, [&](const std::string& key) { return LineOfKey(root, key); });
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

}  // namespace hopsweep::spec
