#include "client/sample_report.h"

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
  const bool has_gait =
      s.status == model::SampleStatus::kOk || s.status == model::SampleStatus::kMotorSaturates;
  auto value = [has_gait](double v) { return has_gait ? std::optional<double>(v) : std::nullopt; };
  report.AddText("status", "status", std::string(model::Name(s.status)));
  if (!s.message.empty()) report.AddText("message", "reason", s.message);
  report.Add("xdot0", "apex speed x_dot0", value(s.apex_speed_m_per_s), "m/s");
  report.Add("stance_time", "stance time T_s", value(s.stance_time_s), "s");
  report.Add("flight_time", "flight time T_f", value(s.flight_time_s), "s");
  report.Add("x_s", "stance distance x_s", value(s.stance_distance_m), "m");
  report.Add("x_f", "flight distance x_f", value(s.flight_distance_m), "m");
  report.Add("ldot_td", "leg speed at touchdown", value(s.touchdown_length_rate_m_per_s), "m/s");
  report.Add("thetadot_td", "leg angular rate at touchdown",
             value(s.touchdown_angle_rate_rad_per_s), "rad/s");
  report.Add("ldot_absmax", "max |leg speed| in stance", value(s.max_length_rate_m_per_s), "m/s");
  report.Add("l_min", "leg length at mid-stance", value(s.min_leg_length_m), "m");
  report.Add("b_tot", "total damping b_tot", value(s.total_damping_N_s_per_m), "N s/m");
  report.Add("p", "integral of l_dot^2", value(s.length_rate_integral_m2_per_s), "m^2/s");
  report.Add("touchdown_loss", "touchdown impact loss", value(s.touchdown_loss_J), "J");
  report.Add("e_s", "energy per stance e_s", value(s.stance_energy_J), "J");
  report.Add("ehat", "energy per metre e_hat", value(s.energy_per_metre_J_per_m), "J/m");
  report.Add("v_td", "voltage at touchdown", value(s.touchdown_voltage_V), "V");
  report.Add("v_peak", "peak voltage", value(s.peak_voltage_V), "V");
  report.Add("i_peak", "peak current", value(s.peak_current_A), "A");
  report.AddBool("feasible_td", "motor feasible (touchdown test)", s.feasible_touchdown);
  report.AddBool("feasible_stance", "motor feasible (whole stance)", s.feasible_stance);
  if (params.model.kind == model::ModelKind::kFull) {
    report.Add("hip_torque_peak", "peak hip torque in flight", value(s.hip_torque_peak_Nm), "N m");
    report.Add("pitch_excursion_deg", "body pitch excursion in flight",
               value(s.pitch_excursion_rad * kRadToDeg), "deg");
  }
  report.Add("gait_residual", "gait residual theta(t_mid)", s.stats.residual_rad, "rad");
  report.Add("integrations", "half-stance integrations", s.stats.integrations, "");
  report.Add("rhs_evals", "RHS evaluations", static_cast<double>(s.stats.rhs_evals), "");
}

}  // namespace hopsweep::client
