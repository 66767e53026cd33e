#include <cmath>
#include <ostream>

#include "client/commands/core_commands.h"
#include "client/output/report.h"
#include "client/output/sample_report.h"
#include "core/model/sample.h"
#include "core/model/units.h"

namespace hopsweep::client {

Registered AddSample(CLI::App& sub) {
  auto c = std::make_shared<SampleCommand>();
  AddRobotOptions(sub, c->robot);
  sub.add_option("--theta0", c->theta0_deg, "touchdown angle, deg, in (0, 80)")->required();
  sub.add_flag("--json", c->json, "print one JSON object");
  return Bind(c, RunSample);
}

int RunSample(const SampleCommand& command, std::ostream& out) {
  const model::HopperParams params = ToParams(command.robot);
  const model::GaitParams gait{command.robot.apex_height_m, command.theta0_deg * model::kDegToRad};
  model::Validate(params, gait);

  model::Workspace workspace;
  const model::Sample sample = model::ComputeSample(params, gait, workspace);

  Report report;
  AddInputs(report, params, gait.apex_height_m, command.theta0_deg);
  AddSample(report, params, sample);
  report.AddList("defaults_used", "defaults used", DefaultsUsed(command.robot));
  out << (command.json ? report.ToJson().dump() + "\n" : report.ToTable());
  return 0;
}

}  // namespace hopsweep::client
