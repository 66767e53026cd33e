#include "core/spec/spec_validation.h"

#include <algorithm>
#include <string>

#include "core/model/units.h"
#include "core/model/validation_error.h"
#include "core/spec/point_decoding.h"

namespace hopsweep::spec {
namespace {

using model::kDegToRad;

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

std::uint64_t CountPoints(const SweepSpec& spec, const SpecLimits& limits, const FailFn& fail) {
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
void CheckAxisValues(const SweepSpec& spec, const NamedAxes& named, const FailFn& fail, const LineFn& line_of) {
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
void CheckCorners(const SweepSpec& spec, const NamedAxes& named, const FailFn& fail, const LineFn& line_of) {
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

}  // namespace

void ValidateAndCount(SweepSpec& spec, const SpecLimits& limits, const FailFn& fail, const LineFn& line_of) {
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


}  // namespace hopsweep::spec
