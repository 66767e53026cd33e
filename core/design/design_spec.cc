#include "core/design/design_spec.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "core/model/validation_error.h"
#include "core/model/enum_names.h"
#include "core/spec/spec_error.h"

namespace hopsweep::design {
namespace {

constexpr model::EnumNames<Objective, 2> kObjectiveNames{{
    {Objective::kEhatOpt, "ehat_opt"},
    {Objective::kEhatOptStable, "ehat_opt_stable"},
}};

// The parameters a design may vary: the robot's and the motor's, never the gait (h, theta0:
// theta0 is each evaluation's own optimum, h a cell of the base spec) nor the solver.
constexpr std::string_view kDesignParams[] = {"m", "k", "L", "Ib", "Il", "b", "g", "km", "ge", "r", "vmax"};
constexpr std::string_view kMotorParams[] = {"km", "ge", "r", "vmax"};

// Bounds on the search itself: a scan of 2..1001 values per variable (a dense grid, to check a search against), at most 10^5 evaluations,
// an x tolerance between 1e-8 and 0.1 of each variable's (log) range.
constexpr int kMaxScan = 1001;
constexpr int kMaxEvaluations = 100'000;
// Points per Pareto front searched for (each a local search): 0 to 20.
constexpr int kMaxFrontPoints = 20;
// Forward speeds a constraint may ask for, m/s: a hopper of the paper's size runs at 0.5-5 m/s.
constexpr double kMaxSpeedConstraint = 50.0;
// Cells a design is averaged over (each costs one optimum search per evaluation).
constexpr std::uint64_t kMaxCells = 64;

bool Contains(std::span<const std::string_view> list, std::string_view name) {
  for (std::string_view s : list) {
    if (s == name) return true;
  }
  return false;
}

std::string Joined(std::span<const std::string_view> list) {
  std::string out;
  for (std::string_view s : list) out += (out.empty() ? "" : ", ") + std::string(s);
  return out;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const toml::node& node, const std::string& key, const std::string& reason) const {
    std::ostringstream value;
    if (node.is_string()) value << '"' << *node.value<std::string>() << '"';
    else if (node.is_number()) value << *node.value<double>();
    else if (node.is_boolean()) value << (*node.value<bool>() ? "true" : "false");
    throw spec::SpecError(source_, static_cast<int>(node.source().begin.line), key, value.str(), reason);
  }

  const toml::table& Table(const toml::node& node, const std::string& key) const {
    if (!node.is_table()) Fail(node, key, "expected a table");
    return *node.as_table();
  }
  double Number(const toml::node& node, const std::string& key) const {
    if (!node.is_number() || !std::isfinite(*node.value<double>())) Fail(node, key, "expected a finite number");
    return *node.value<double>();
  }
  int Integer(const toml::node& node, const std::string& key, int lo, int hi) const {
    if (!node.is_integer()) Fail(node, key, "expected an integer");
    const std::int64_t v = *node.value<std::int64_t>();
    if (v < lo || v > hi) Fail(node, key, "out of range: " + std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v);
  }
  bool Boolean(const toml::node& node, const std::string& key) const {
    if (!node.is_boolean()) Fail(node, key, "expected true or false");
    return *node.value<bool>();
  }
  std::string String(const toml::node& node, const std::string& key) const {
    if (!node.is_string()) Fail(node, key, "expected a string");
    return *node.value<std::string>();
  }
  void Only(const toml::table& table, const std::string& prefix, std::span<const std::string_view> allowed) const {
    for (auto&& [key, node] : table) {
      if (!Contains(allowed, key.str())) {
        Fail(node, prefix + std::string(key.str()), "unknown key (allowed: " + Joined(allowed) + ")");
      }
    }
  }

 private:
  std::string source_;
};

// The robot parameters [[rows]] may set, by the name a design variable uses.
constexpr std::pair<std::string_view, spec::AxisParam> kRowParams[] = {
    {"m", spec::AxisParam::kMass},       {"k", spec::AxisParam::kStiffness},
    {"L", spec::AxisParam::kLegLength},  {"Ib", spec::AxisParam::kBodyInertia},
    {"Il", spec::AxisParam::kLegInertia}, {"b", spec::AxisParam::kDamping},
    {"g", spec::AxisParam::kGravity},
};

bool RowsSet(const spec::Axis& rows, std::string_view name) {
  for (const auto& [row_name, param] : kRowParams) {
    if (row_name != name) continue;
    for (const spec::ParamSet& set : rows.sets) {
      for (const auto& number : set.numbers) {
        if (number.first == param) return true;
      }
    }
  }
  return false;
}

// The base spec's axis of more than one value along which `name` varies, if any: a design
// variable must have one value there (the design sets it), else its cells would collide.
std::optional<std::string> AxisOf(const spec::SweepSpec& base, std::string_view name) {
  for (const spec::Axis& axis : base.axes) {
    // [[rows]] name robot values: even one row setting a variable would hide the design's value.
    if (axis.param == spec::AxisParam::kRow && RowsSet(axis, name)) return axis.name;
    if (axis.size() < 2) continue;
    if (axis.name == "robot." + std::string(name)) return axis.name;
    if (axis.param == spec::AxisParam::kMotor && Contains(kMotorParams, name)) return axis.name;
  }
  return std::nullopt;
}

// Whether every cell's motor has a V_max (given in the spec, or a design variable).
bool HasVoltageLimit(const DesignSpec& d) {
  for (const DesignVariable& v : d.variables) {
    if (v.name == "vmax") return true;
  }
  for (std::uint64_t cell = 0; cell < d.base.total_points; ++cell) {
    if (!spec::PointAt(d.base, cell).params.motor.max_voltage_V) return false;
  }
  return true;
}

DesignVariable ParseVariable(const Reader& in, const toml::table& t, const std::string& key) {
  constexpr std::string_view kKeys[] = {"name", "from", "to", "log"};
  in.Only(t, key + ".", kKeys);
  for (const char* part : {"name", "from", "to"}) {
    if (!t.contains(part)) in.Fail(t, key, std::string("missing '") + part + "'");
  }
  DesignVariable v;
  v.name = in.String(*t.get("name"), key + ".name");
  if (!Contains(kDesignParams, v.name)) {
    in.Fail(*t.get("name"), key + ".name", "not a robot or motor parameter (allowed: " + Joined(kDesignParams) + ")");
  }
  v.field = model::FindParamField(v.name);
  v.from = in.Number(*t.get("from"), key + ".from");
  v.to = in.Number(*t.get("to"), key + ".to");
  if (!(v.to > v.from)) in.Fail(*t.get("to"), key + ".to", "empty bounds: needs from < to (from = " + [&] {
    std::ostringstream s; s << v.from; return s.str(); }() + ")");
  if (auto n = t.get("log")) v.log = in.Boolean(*n, key + ".log");
  if (v.log && !(v.from > 0)) in.Fail(*t.get("from"), key + ".from", "a log-scaled variable needs from > 0");
  return v;
}

void ParseConstraints(const Reader& in, const toml::table& t, DesignSpec& d, bool& motor_given) {
  constexpr std::string_view kKeys[] = {"self_stable", "motor_feasible", "min_speed", "min_margin", "theta0_within_bounds"};
  in.Only(t, "design.constraints.", kKeys);
  DesignConstraints& c = d.constraints;
  if (auto n = t.get("self_stable")) c.self_stable = in.Boolean(*n, "design.constraints.self_stable");
  if (auto n = t.get("motor_feasible")) {
    c.motor_feasible = in.Boolean(*n, "design.constraints.motor_feasible");
    motor_given = true;
  }
  if (auto n = t.get("theta0_within_bounds")) {
    c.theta0_within_bounds = in.Boolean(*n, "design.constraints.theta0_within_bounds");
  }
  if (auto n = t.get("min_margin")) {
    c.min_stability_margin = in.Number(*n, "design.constraints.min_margin");
    if (!(c.min_stability_margin >= 0 && c.min_stability_margin < 1)) {
      in.Fail(*n, "design.constraints.min_margin", "out of range: 0 <= min_margin < 1 (1 - |lambda|)");
    }
    if (!d.base.base.solver.stability) {
      in.Fail(*n, "design.constraints.min_margin", "needs every sample's eigenvalue: [solver] stability = true (the default)");
    }
  }
  if (auto n = t.get("min_speed")) {
    c.min_speed_m_per_s = in.Number(*n, "design.constraints.min_speed");
    if (!(c.min_speed_m_per_s >= 0 && c.min_speed_m_per_s <= kMaxSpeedConstraint)) {
      in.Fail(*n, "design.constraints.min_speed", "out of range: 0 to 50 m/s");
    }
  }
}

void ParseSearch(const Reader& in, const toml::table& t, SearchSettings& s) {
  if (auto n = t.get("scan")) s.scan = in.Integer(*n, "design.scan", 2, kMaxScan);
  if (auto n = t.get("max_evaluations")) s.max_evaluations = in.Integer(*n, "design.max_evaluations", 1, kMaxEvaluations);
  if (auto n = t.get("front_points")) s.front_points = in.Integer(*n, "design.front_points", 0, kMaxFrontPoints);
  if (auto n = t.get("xtol")) {
    s.xtol = in.Number(*n, "design.xtol");
    if (!(s.xtol >= 1e-8 && s.xtol <= 0.1)) in.Fail(*n, "design.xtol", "out of range: 1e-8 to 0.1");
  }
}

// Every cell of the base spec must take each variable's bounds: the model's own ranges
// (k > 0, ...) and a flight phase at the search range's largest angle.
void CheckBounds(const Reader& in, const toml::array& vars, const DesignSpec& d) {
  for (std::size_t i = 0; i < d.variables.size(); ++i) {
    for (const char* end : {"from", "to"}) {
      std::vector<double> x;
      for (const DesignVariable& v : d.variables) x.push_back(v.from);
      x[i] = std::string(end) == "from" ? d.variables[i].from : d.variables[i].to;
      for (std::uint64_t cell = 0; cell < d.base.total_points; ++cell) {
        const spec::Point p = DesignPoint(d, cell, x);
        try {
          model::Validate(p.params);
          model::ValidateApexHeight(p.params, p.gait.apex_height_m);
        } catch (const model::ValidationError& e) {
          const std::string key = "design.variables[" + std::to_string(i) + "]." + end;
          in.Fail(*vars.get(i)->as_table()->get(end), key, std::string("outside the model's range: ") + e.what());
        }
      }
    }
  }
}

}  // namespace

std::string_view Name(Objective objective) { return model::NameIn(kObjectiveNames, objective); }
std::optional<Objective> ParseObjective(std::string_view name) { return model::ParseIn(kObjectiveNames, name); }

spec::Point DesignPoint(const DesignSpec& spec, std::uint64_t cell, const std::vector<double>& x) {
  spec::Point p = spec::PointAt(spec.base, cell);
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    const bool ok = spec.variables[i].field->set(x[i], p.params, p.gait);
    (void)ok;  // every design variable is a number field (kDesignParams)
  }
  return p;
}

DesignSpec ParseDesignSpec(const std::string& text, const std::string& source, spec::SpecLimits limits) {
  limits.design_section = true;
  DesignSpec d;
  d.base = spec::ParseSpec(text, source, limits);
  const toml::table root = toml::parse(text, source);  // ParseSpec has checked its syntax
  const Reader in(source);
  const toml::node* dn = root.get("design");
  if (dn == nullptr) throw spec::SpecError(source, 0, "design", "", "missing: a design spec needs a [design] table");
  const toml::table& t = in.Table(*dn, "design");
  constexpr std::string_view kKeys[] = {"objective", "variables", "constraints", "scan", "max_evaluations", "xtol",
                                        "front_points"};
  in.Only(t, "design.", kKeys);
  if (!d.base.optimize) {
    in.Fail(t, "robot.theta0", "a design's every evaluation is a per-cell optimum: needs theta0 = \"optimize\"");
  }
  if (d.base.total_points > kMaxCells) {
    in.Fail(t, "design", "the base spec has " + std::to_string(d.base.total_points) +
                             " cells; a design is averaged over at most 64");
  }
  if (auto n = t.get("objective")) {
    const auto o = ParseObjective(in.String(*n, "design.objective"));
    if (!o) in.Fail(*n, "design.objective", "expected one of " + model::NamesIn(kObjectiveNames));
    d.objective = *o;
  }
  const toml::array* vars = t.contains("variables") ? t.get("variables")->as_array() : nullptr;
  if (vars == nullptr || vars->empty()) {
    in.Fail(t, "design.variables", "expected [[design.variables]] tables, at least one");
  }
  for (std::size_t i = 0; i < vars->size(); ++i) {
    const std::string key = "design.variables[" + std::to_string(i) + "]";
    DesignVariable v = ParseVariable(in, in.Table(*vars->get(i), key), key);
    const toml::node& name = *vars->get(i)->as_table()->get("name");
    for (const DesignVariable& earlier : d.variables) {
      if (earlier.name == v.name) in.Fail(name, key + ".name", "named twice");
    }
    if (auto axis = AxisOf(d.base, v.name)) {
      in.Fail(name, key + ".name", "varies along the base spec's axis " + *axis + ": give it one value there");
    }
    d.variables.push_back(std::move(v));
  }
  bool motor_given = false;
  if (auto n = t.get("constraints")) ParseConstraints(in, in.Table(*n, "design.constraints"), d, motor_given);
  ParseSearch(in, t, d.search);

  // The constraint set must be one an evaluation can meet.
  const bool has_vmax = HasVoltageLimit(d);
  if (!motor_given) d.constraints.motor_feasible = has_vmax;
  const toml::node* cn = t.get("constraints");
  if (d.constraints.motor_feasible && !has_vmax) {
    in.Fail(*cn->as_table()->get("motor_feasible"), "design.constraints.motor_feasible",
            "the motor has no voltage limit to hold: set motor.vmax, or motor_feasible = false");
  }
  const bool stable_search = d.base.optimize->stable;
  if (d.objective == Objective::kEhatOptStable) {
    if (!stable_search) {
      in.Fail(*t.get("objective"), "design.objective",
              "ehat_opt_stable needs the self-stable set of every cell: [optimize] stable = true");
    }
    if (cn != nullptr && cn->as_table()->contains("self_stable") && !d.constraints.self_stable) {
      in.Fail(*cn->as_table()->get("self_stable"), "design.constraints.self_stable",
              "contradicts objective = \"ehat_opt_stable\" (the cheapest self-stable gait): remove it or set true");
    }
    d.constraints.self_stable = true;
  }
  if (d.constraints.self_stable && !d.base.base.solver.stability) {
    in.Fail(*cn->as_table()->get("self_stable"), "design.constraints.self_stable",
            "needs every sample's eigenvalue: [solver] stability = true (the default)");
  }
  double scan_points = 1;
  for (std::size_t i = 0; i < d.variables.size(); ++i) scan_points *= d.search.scan;
  if (scan_points > d.search.max_evaluations) {
    in.Fail(t.contains("scan") ? *t.get("scan") : t, "design.scan",
            "the scan alone (scan^" + std::to_string(d.variables.size()) + " = " +
                std::to_string(static_cast<long long>(scan_points)) + " designs) exceeds max_evaluations = " +
                std::to_string(d.search.max_evaluations));
  }
  CheckBounds(in, *vars, d);
  return d;
}

bool HasDesignTable(const std::string& text) {
  try {
    return toml::parse(text).contains("design");
  } catch (const toml::parse_error&) {
    return false;
  }
}

std::string DesignId(const std::string& spec_text) {
  // FNV-1a, 64 bits: the same on every build and machine (std::hash is not).
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : spec_text) h = (h ^ c) * 1099511628211ull;
  char id[32];
  std::snprintf(id, sizeof id, "design-%016llx", static_cast<unsigned long long>(h));
  return id;
}

DesignSpec LoadDesignFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw spec::SpecError(path, 0, "(file)", "", "cannot be read");
  std::ifstream in(path);
  std::stringstream text;
  if (!in || !(text << in.rdbuf())) throw spec::SpecError(path, 0, "(file)", "", "cannot be read");
  return ParseDesignSpec(text.str(), path);
}

}  // namespace hopsweep::design
