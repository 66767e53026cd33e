#include "core/model/sample_fields.h"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace hopsweep::model {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// clang-format off
constexpr std::array kFields = {
  SampleField{"xdot0", "apex speed x_dot0", "m/s", [](const Sample& s) { return s.apex_speed_m_per_s; }, true, {}},
  SampleField{"stance_time", "stance time T_s", "s", [](const Sample& s) { return s.stance_time_s; }, true, {}},
  SampleField{"flight_time", "flight time T_f", "s", [](const Sample& s) { return s.flight_time_s; }, true, {}},
  SampleField{"x_s", "stance distance x_s", "m", [](const Sample& s) { return s.stance_distance_m; }, true, {}},
  SampleField{"x_f", "flight distance x_f", "m", [](const Sample& s) { return s.flight_distance_m; }, true, {}},
  SampleField{"ldot_td", "leg speed at touchdown", "m/s", [](const Sample& s) { return s.touchdown_length_rate_m_per_s; }, true, {}},
  SampleField{"thetadot_td", "leg angular rate at touchdown", "rad/s", [](const Sample& s) { return s.touchdown_angle_rate_rad_per_s; }, true, {}},
  SampleField{"ldot_absmax", "max |leg speed| in stance", "m/s", [](const Sample& s) { return s.max_length_rate_m_per_s; }, true, {}},
  SampleField{"l_min", "leg length at mid-stance", "m", [](const Sample& s) { return s.min_leg_length_m; }, true, {}},
  SampleField{"b_tot", "total damping b_tot", "N s/m", [](const Sample& s) { return s.total_damping_N_s_per_m; }, true, {}},
  SampleField{"p", "integral of l_dot^2", "m^2/s", [](const Sample& s) { return s.length_rate_integral_m2_per_s; }, true, {}},
  SampleField{"touchdown_loss", "touchdown impact loss", "J", [](const Sample& s) { return s.touchdown_loss_J; }, true, {}},
  SampleField{"e_s", "energy per stance e_s", "J", [](const Sample& s) { return s.stance_energy_J; }, true, {}},
  SampleField{"ehat", "energy per metre e_hat", "J/m", [](const Sample& s) { return s.energy_per_metre_J_per_m; }, true, {}},
  SampleField{"v_td", "voltage at touchdown", "V", [](const Sample& s) { return s.touchdown_voltage_V; }, true, {}},
  SampleField{"v_peak", "peak voltage", "V", [](const Sample& s) { return s.peak_voltage_V; }, true, {}},
  SampleField{"i_peak", "peak current", "A", [](const Sample& s) { return s.peak_current_A; }, true, {}},
  SampleField{"feasible_td", "motor feasible (touchdown test)", "", [](const Sample& s) { return s.feasible_touchdown ? 1.0 : 0.0; }, true, {}},
  SampleField{"feasible_stance", "motor feasible (whole stance)", "", [](const Sample& s) { return s.feasible_stance ? 1.0 : 0.0; }, true, {}},
  SampleField{"hip_torque_peak", "peak hip torque in flight", "N m", [](const Sample& s) { return s.hip_torque_peak_Nm; }, true, {}},
  SampleField{"pitch_excursion_deg", "body pitch excursion over the hop", "deg", [](const Sample& s) { return s.pitch_excursion_rad * kRadToDeg; }, true, {}},
  SampleField{"gait_residual", "gait residual theta(t_mid)", "rad", [](const Sample& s) { return s.stats.residual_rad; }, false, {}},
  SampleField{"integrations", "half-stance integrations", "", [](const Sample& s) { return static_cast<double>(s.stats.integrations); }, false, {}},
  SampleField{"rhs_evals", "RHS evaluations", "", [](const Sample& s) { return static_cast<double>(s.stats.rhs_evals); }, false, {}},
  SampleField{"steps", "integrator steps", "", [](const Sample& s) { return static_cast<double>(s.stats.steps); }, false, {}},
  SampleField{"iterations", "root-finder iterations", "", [](const Sample& s) { return static_cast<double>(s.stats.iterations); }, false, {}},
  SampleField{"apex_eigenvalue", "apex return-map eigenvalue", "", [](const Sample& s) { return s.apex_eigenvalue; }, true, "stability_computed"},
  SampleField{"self_stable", "self-stable (|eigenvalue| < 1)", "", [](const Sample& s) { return s.self_stable ? 1.0 : 0.0; }, true, "stability_computed"},
  SampleField{"stability_computed", "apex eigenvalue computed", "", [](const Sample& s) { return s.stability == StabilityStatus::kOk ? 1.0 : 0.0; }, true, {}},
};
// clang-format on

}  // namespace

std::span<const SampleField> SampleFields() { return kFields; }

std::size_t SampleFieldIndex(std::string_view name) {
  for (std::size_t i = 0; i < kFields.size(); ++i) {
    if (kFields[i].name == name) return i;
  }
  throw std::out_of_range("no sample field " + std::string(name));
}

namespace {

// Each field's known_if flag as an index, looked up by name once: FieldKnown runs for every
// output of every stored sample read back.
constexpr std::size_t kAlwaysKnown = static_cast<std::size_t>(-1);

const std::vector<std::size_t>& KnownIfFlags() {
  static const std::vector<std::size_t> flags = [] {
    std::vector<std::size_t> f;
    for (const SampleField& field : kFields) f.push_back(field.known_if.empty() ? kAlwaysKnown : SampleFieldIndex(field.known_if));
    return f;
  }();
  return flags;
}

}  // namespace

bool FieldKnown(std::size_t field, SampleStatus status, std::span<const double> values) {
  const SampleField& f = kFields[field];
  if (f.gait_only && !HasGait(status)) return false;
  const std::size_t flag = KnownIfFlags()[field];
  if (flag == kAlwaysKnown) return true;
  return flag < values.size() && values[flag] == 1.0;
}

bool HasGait(SampleStatus status) {
  return status == SampleStatus::kOk || status == SampleStatus::kMotorSaturates;
}

bool HasGait(const Sample& s) { return HasGait(s.status); }

std::span<const SampleStatus> AllSampleStatuses() {
  static constexpr SampleStatus kAll[] = {SampleStatus::kOk, SampleStatus::kNoPeriodicGait, SampleStatus::kFalls,
                                          SampleStatus::kMotorSaturates, SampleStatus::kIntegratorFailed};
  return kAll;
}

std::optional<SampleStatus> ParseSampleStatus(std::string_view name) { return ParseIn(kSampleStatusNames, name); }

}  // namespace hopsweep::model
