#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>

#include "client/analysis/fit_file.h"
#include "client/commands/analysis_commands.h"
#include "core/model/params.h"

// hopsweep predict: theta0,opt from a fit file (`hopsweep fit ... --out FILE`) at one robot.

namespace hopsweep::client {

Registered AddPredict(CLI::App& sub) {
  auto c = std::make_shared<PredictCommand>();
  sub.add_option("--fit", c->fit_path, "fit file written by `hopsweep fit --out`")->required();
  sub.add_option("--m", c->robot.mass_kg, "body mass, kg (default 10)");
  sub.add_option("--k", c->robot.stiffness_N_per_m, "leg stiffness, N/m (default 10000)");
  sub.add_option("--L", c->robot.leg_length_m, "leg rest length, m (default 0.5)");
  sub.add_option("--h", c->apex_height_m, "apex height, m, > L")->required();
  sub.add_option("--g", c->robot.gravity_m_per_s2, "gravity, m/s^2 (default 9.81)");
  sub.add_option("--km", c->motor.torque_constant_Nm_per_A, "motor torque constant, N m/A (default 0.04)");
  sub.add_option("--ge", c->motor.transmission_rad_per_m, "transmission ratio, rad/m (default 50)");
  sub.add_option("--r", c->motor.resistance_ohm, "motor resistance, ohm (default 4)");
  sub.add_flag("--json", c->json, "print one JSON object");
  return Bind(c, RunPredict);
}

int RunPredict(const PredictCommand& c, std::ostream& out) {
  model::HopperParams params;
  params.robot = c.robot;
  model::Validate(params);  // m, k, L, g: the same ranges and messages as the robot flags
  const analysis::FitFile file = analysis::ReadFitFile(c.fit_path);
  const analysis::Prediction p = analysis::Predict(
      file, {c.robot.mass_kg, c.robot.stiffness_N_per_m, c.robot.leg_length_m, c.apex_height_m,
             c.robot.gravity_m_per_s2, c.motor.torque_constant_Nm_per_A, c.motor.transmission_rad_per_m,
             c.motor.resistance_ohm});
  // Axes a surface was not fitted over (constant in its sweep) are not checked: the factor does
  // not depend on them there, but the prediction is an extrapolation in them; say so.
  std::vector<std::string> notes = file.dropped_terms;
  if (c.json) {
    nlohmann::ordered_json json = {{"fit", std::string(analysis::Name(file.fit))}, {"fit_file", c.fit_path}, {"sweep_id", file.sweep_id},
                                   {"m", c.robot.mass_kg}, {"k", c.robot.stiffness_N_per_m}, {"L", c.robot.leg_length_m},
                                   {"h", c.apex_height_m}, {"g", c.robot.gravity_m_per_s2},
                                   {"theta0_deg", p.theta0_deg}, {"theta_an_deg", p.theta_an_deg}, {"factor", p.factor}};
    if (file.surface) json["physics_model"] = file.surface->physics_model;
    json["not_fitted"] = notes;
    out << json.dump() << "\n";
    return 0;
  }
  char line[160];
  out << "prediction of the " << analysis::Name(file.fit) << " fit of sweep " << file.sweep_id
      << (file.surface ? " (" + file.surface->physics_model + " model)" : "") << "\n";
  std::snprintf(line, sizeof line, "  robot                  m %g kg, k %g N/m, L %g m, h %g m, g %g m/s^2\n", c.robot.mass_kg,
                c.robot.stiffness_N_per_m, c.robot.leg_length_m, c.apex_height_m, c.robot.gravity_m_per_s2);
  out << line;
  std::snprintf(line, sizeof line, "  theta0,opt (fit)       %.4f deg\n", p.theta0_deg);
  out << line;
  std::snprintf(line, sizeof line, "  theta_an (prefactor-free) %.4f deg\n", p.theta_an_deg);
  out << line;
  std::snprintf(line, sizeof line, "  factor applied         %.6f\n", p.factor);
  out << line;
  for (const std::string& n : notes) out << "  not fitted over (extrapolated): " << n << "\n";
  return 0;
}

}  // namespace hopsweep::client
