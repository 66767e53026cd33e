#include <cstdio>
#include <ostream>

#include "client/commands/core_commands.h"
#include "client/output/report.h"
#include "core/spec/job_plan.h"
#include "core/spec/sweep_spec.h"

namespace hopsweep::client {

Registered AddPlan(CLI::App& sub) {
  auto c = std::make_shared<PlanCommand>();
  sub.add_option("spec", c->spec_path, "sweep spec (TOML)")->required();
  sub.add_option("--max-points", c->max_points, "reject grids above this many points");
  sub.add_flag("--json", c->json, "print one JSON object");
  return Bind(c, RunPlan);
}

int RunPlan(const PlanCommand& command, std::ostream& out) {
  const spec::SweepSpec sweep = spec::LoadSpecFile(command.spec_path, {command.max_points});
  Report report;
  report.AddText("name", "sweep", sweep.name);
  report.Add("points", "grid points", static_cast<double>(sweep.total_points), "");
  std::vector<std::string> axes;
  for (const spec::Axis& axis : sweep.axes) {
    axes.push_back(axis.name + " (" + std::to_string(axis.size()) + ")");
  }
  report.AddList("axes", "axes", axes);
  report.Add("theta0_per_cell", "theta0 values per cell",
             static_cast<double>(spec::Theta0Count(sweep)), "");
  report.Add("jobs", "jobs", static_cast<double>(spec::JobCount(sweep)), "");
  report.Add("job_size", "points per job", static_cast<double>(spec::JobSize(sweep)), "");
  const double seconds = spec::EstimatedSeconds(sweep);
  report.Add("estimated_core_seconds", "estimated run time, one core", seconds, "s");
  report.Add("estimated_seconds_2_workers", "estimated run time, 2 workers", seconds / 2, "s");
  out << (command.json ? report.ToJson().dump() + "\n" : report.ToTable());
  return 0;
}

}  // namespace hopsweep::client
