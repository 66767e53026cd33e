#include "core/spec/point_decoding.h"

#include "core/model/units.h"

namespace hopsweep::spec {
namespace {

using model::kDegToRad;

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

}  // namespace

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
