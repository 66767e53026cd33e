#include "client/output/sample_report.h"

#include <vector>

#include "core/model/sample_fields.h"

namespace hopsweep::client {

void AddInputs(Report& report, const model::HopperParams& params, double apex_height_m,
               std::optional<double> theta0_deg) {
  const model::RobotParams& r = params.robot;
  const model::MotorParams& m = params.motor;
  report.AddText("model", "model", std::string(model::Name(params.model.kind)));
  if (params.model.kind == model::ModelKind::kFull) {
    report.AddText("touchdown", "touchdown", std::string(model::Name(params.model.touchdown)));
  }
  report.Add("m", "mass m", r.mass_kg, "kg");
  report.Add("k", "stiffness k", r.stiffness_N_per_m, "N/m");
  report.Add("L", "leg length L", r.leg_length_m, "m");
  report.Add("h", "apex height h", apex_height_m, "m");
  if (theta0_deg) report.Add("theta0_deg", "touchdown angle theta0", *theta0_deg, "deg");
  report.Add("b", "friction b", r.damping_N_s_per_m, "N s/m");
  report.Add("km", "torque constant k_m", m.torque_constant_Nm_per_A, "N m/A");
  report.Add("ge", "transmission g_e", m.transmission_rad_per_m, "rad/m");
  report.Add("r", "resistance r", m.resistance_ohm, "ohm");
  report.Add("vmax", "max voltage V_max", m.max_voltage_V, "V");
  if (params.model.kind == model::ModelKind::kFull) {
    report.Add("Ib", "body inertia I_b", r.body_inertia_kg_m2, "kg m^2");
    report.Add("Il", "leg inertia I_l", r.leg_inertia_kg_m2, "kg m^2");
  }
  report.Add("g", "gravity g", r.gravity_m_per_s2, "m/s^2");
  report.Add("rtol", "integrator rtol", params.solver.rtol, "");
}

void AddSample(Report& report, const model::HopperParams& params, const model::Sample& s) {
  report.AddText("status", "status", std::string(model::Name(s.status)));
  if (!s.message.empty()) report.AddText("message", "reason", s.message);
  const bool full = params.model.kind == model::ModelKind::kFull;
  std::vector<double> values;
  for (const model::SampleField& f : model::SampleFields()) values.push_back(f.get(s));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const model::SampleField& f = model::SampleFields()[i];
    const bool full_only = f.name == "hip_torque_peak" || f.name == "pitch_excursion_deg";
    if (full_only && !full) continue;
    // The same null rule as the store's (a field that needs a gait or a computed eigenvalue).
    const bool known = model::FieldKnown(i, s.status, values);
    if (f.name == "feasible_td" || f.name == "feasible_stance") {
      report.AddBool(std::string(f.name), std::string(f.label), values[i] != 0.0);  // false without a gait
      continue;
    }
    if (f.name == "self_stable" || f.name == "stability_computed") {
      report.AddBool(std::string(f.name), std::string(f.label),
                     known ? std::optional<bool>(values[i] != 0.0) : std::nullopt);
      continue;
    }
    report.Add(std::string(f.name), std::string(f.label),
               known ? std::optional<double>(values[i]) : std::nullopt, std::string(f.unit));
  }
}

}  // namespace hopsweep::client
