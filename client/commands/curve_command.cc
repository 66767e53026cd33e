#include <cmath>
#include <cstdio>
#include <ostream>

#include "client/commands/core_commands.h"
#include "client/output/sample_report.h"
#include "core/model/sample.h"
#include "core/model/units.h"
#include "core/model/validation_error.h"
#include "core/model/warm_start.h"

namespace hopsweep::client {
namespace {

void ValidateRange(const CurveCommand& c) {
  if (!(c.step_deg > 0.0) || !std::isfinite(c.step_deg)) {
    throw model::ValidationError("step", c.step_deg, "a finite value > 0 deg");
  }
  if (!(c.to_deg >= c.from_deg)) {
    throw model::ValidationError("to", c.to_deg, "a value >= from = " + std::to_string(c.from_deg));
  }
  // Bounded so a typo cannot ask for millions of samples from an interactive command.
  constexpr double kMaxPoints = 10000;
  if ((c.to_deg - c.from_deg) / c.step_deg > kMaxPoints) {
    throw model::ValidationError("step", c.step_deg, "at most 10000 points between from and to");
  }
}

}  // namespace

Registered AddCurve(CLI::App& sub) {
  auto c = std::make_shared<CurveCommand>();
  AddRobotOptions(sub, c->robot);
  sub.add_option("--from", c->from_deg, "first theta0, deg (default 5)");
  sub.add_option("--to", c->to_deg, "last theta0, deg (default 30)");
  sub.add_option("--step", c->step_deg, "theta0 step, deg (default 0.5)");
  sub.add_flag("--csv", c->csv, "print CSV with a header row");
  return Bind(c, RunCurve);
}

int RunCurve(const CurveCommand& command, std::ostream& out) {
  const model::HopperParams params = ToParams(command.robot);
  const double h = command.robot.apex_height_m;
  ValidateRange(command);
  const int n = static_cast<int>(std::floor((command.to_deg - command.from_deg) / command.step_deg + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    model::Validate(params, model::GaitParams{h, (command.from_deg + i * command.step_deg) * model::kDegToRad});
  }

  model::Workspace workspace;
  model::WarmStart warm;
  std::string text = command.csv ? "theta0_deg,status,xdot0,ehat,v_peak,feasible_stance\n"
                                 : "theta0_deg  status            xdot0 (m/s)  ehat (J/m)   v_peak (V)\n";
  for (int i = 0; i < n; ++i) {
    const double theta_deg = command.from_deg + i * command.step_deg;
    const double theta = theta_deg * model::kDegToRad;
    const model::Sample s =
        model::ComputeSample(params, model::GaitParams{h, theta}, workspace, warm.Guess(theta));
    const bool has_gait =
        s.status == model::SampleStatus::kOk || s.status == model::SampleStatus::kMotorSaturates;
    if (has_gait) warm.Remember(theta, s.apex_speed_m_per_s, s.stats.measured_curvature);
    char line[160];
    if (command.csv) {
      std::snprintf(line, sizeof line, "%.6g,%s,%.12g,%.12g,%.12g,%d\n", theta_deg,
                    std::string(model::Name(s.status)).c_str(), s.apex_speed_m_per_s,
                    s.energy_per_metre_J_per_m, s.peak_voltage_V, s.feasible_stance ? 1 : 0);
    } else {
      std::snprintf(line, sizeof line, "%10.4g  %-16s  %11.6f  %11.7f  %11.4f\n", theta_deg,
                    std::string(model::Name(s.status)).c_str(), s.apex_speed_m_per_s,
                    s.energy_per_metre_J_per_m, s.peak_voltage_V);
    }
    text += line;
  }
  out << text;
  return 0;
}

}  // namespace hopsweep::client
