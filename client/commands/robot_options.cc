#include "client/commands/robot_options.h"

#include "core/model/validation_error.h"

namespace hopsweep::client {
namespace {

template <typename Enum>
Enum Parse(const std::string& field, const std::string& value,
           std::initializer_list<std::pair<const char*, Enum>> choices) {
  std::string allowed;
  for (const auto& [name, e] : choices) {
    if (value == name) return e;
    allowed += (allowed.empty() ? "" : "|") + std::string(name);
  }
  throw model::ValidationError(field, value, "one of " + allowed);
}

}  // namespace

void AddRobotOptions(CLI::App& command, RobotOptions& o) {
  model::RobotParams& r = o.params.robot;
  model::MotorParams& m = o.params.motor;
  model::SolverOptions& s = o.params.solver;
  auto add = [&](const char* name, auto& value, const char* help) {
    CLI::Option* option = command.add_option(name, value, help);
    o.defaultable.push_back(option);
    return option;
  };
  add("--model", o.model, "slip | full (default full: the paper's Sec. V numerical model)");
  add("--touchdown", o.touchdown, "matched | at_rest: leg rate at touchdown (full model)");
  add("--m", r.mass_kg, "body mass, kg (default 10)");
  add("--k", r.stiffness_N_per_m, "leg stiffness, N/m (default 10000)");
  add("--L", r.leg_length_m, "leg rest length, m (default 0.5)");
  add("--h", o.apex_height_m, "apex height, m (default 0.57)");
  add("--b", r.damping_N_s_per_m, "leg viscous friction, N s/m (default 5)");
  add("--km", m.torque_constant_Nm_per_A, "motor torque constant, N m/A (default 0.04)");
  add("--ge", m.transmission_rad_per_m, "transmission ratio, rad/m (default 50)");
  add("--r", m.resistance_ohm, "motor resistance, ohm (default 4)");
  o.vmax_option = add("--vmax", o.vmax_V, "maximum motor voltage, V (default: unlimited)");
  add("--Ib", r.body_inertia_kg_m2, "body pitch inertia, kg m^2 (default 0.5)");
  add("--Il", r.leg_inertia_kg_m2, "leg rotational inertia, kg m^2 (default 0.05)");
  add("--g", r.gravity_m_per_s2, "gravity, m/s^2 (default 9.81)");
  add("--rtol", s.rtol, "integrator relative tolerance (default 1e-10)");
  add("--gait-tol", s.gait_tol_rad, "gait residual tolerance, rad (default 1e-12)");
  add("--integrator", o.integrator, "arkode | cvode (default arkode)");
  add("--method", o.method, "newton | bracketing: gait root finder (default newton)");
  add("--stability", s.stability, "true | false: compute the apex eigenvalue, self-stability (default true)");
}

model::HopperParams ToParams(const RobotOptions& o) {
  model::HopperParams p = o.params;
  p.model.kind = Parse<model::ModelKind>(
      "model", o.model, {{"slip", model::ModelKind::kSlip}, {"full", model::ModelKind::kFull}});
  p.model.touchdown = Parse<model::TouchdownKind>(
      "touchdown", o.touchdown,
      {{"matched", model::TouchdownKind::kMatched}, {"at_rest", model::TouchdownKind::kAtRest}});
  p.solver.integrator = Parse<model::IntegratorKind>(
      "integrator", o.integrator,
      {{"cvode", model::IntegratorKind::kCvodeAdams}, {"arkode", model::IntegratorKind::kArkodeErk}});
  p.solver.method = Parse<model::GaitMethod>(
      "method", o.method,
      {{"newton", model::GaitMethod::kNewton}, {"bracketing", model::GaitMethod::kBracketing}});
  if (o.vmax_option->count() > 0) p.motor.max_voltage_V = o.vmax_V;
  return p;
}

std::vector<std::string> DefaultsUsed(const RobotOptions& o) {
  std::vector<std::string> names;
  for (const CLI::Option* option : o.defaultable) {
    if (option->count() == 0) names.push_back(option->get_name().substr(2));
  }
  return names;
}

}  // namespace hopsweep::client
