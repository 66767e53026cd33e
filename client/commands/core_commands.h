#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>

#include "client/cli/command_list.h"
#include "client/commands/robot_options.h"
#include "core/spec/sweep_spec.h"

// The `hopsweep` commands of the science core and the spec checker: what the front end runs
// in-process (they load neither Fast DDS nor PLplot nor SuiteSparse). Each Run returns the
// exit code and writes its output only once it has been computed.

namespace hopsweep::client {

struct SampleCommand {
  RobotOptions robot;
  double theta0_deg = 0.0;
  bool json = false;
};

// `optimum ID --db DB [--by m,k] [--format F]`: a stored sweep's optimum surface.
struct StoredOptimaCommand {
  std::string sweep_id;
  std::string db;
  std::string by;               // best cell per value of these cell columns
  std::string format = "table";
};
using StoredOptimaRun = int (*)(const StoredOptimaCommand&, std::ostream&);

struct OptimumCommand {
  RobotOptions robot;
  bool json = false;
  StoredOptimaCommand stored;   // with a sweep ID: that form instead
};

// e_hat along a theta0 line (a Fig. 3 curve), warm-started from neighbour to neighbour.
struct CurveCommand {
  RobotOptions robot;
  double from_deg = 5.0;
  double to_deg = 30.0;
  double step_deg = 0.5;
  bool csv = false;
};

// Validates a sweep spec and prints its size, jobs and estimated run time. Writes nothing.
struct PlanCommand {
  std::string spec_path;
  std::uint64_t max_points = spec::kMaxPointsEver;
  bool json = false;
};

int RunSample(const SampleCommand& command, std::ostream& out);

// optimum's flags; `stored` runs the stored-sweep form (AddStoredOptimum); nullptr: that form
// runs in the analysis program (AddOptimum).
Registered AddOptimumWith(CLI::App& subcommand, StoredOptimaRun stored);
int RunOptimum(const OptimumCommand& command, std::ostream& out);

int RunCurve(const CurveCommand& command, std::ostream& out);

int RunPlan(const PlanCommand& command, std::ostream& out);

}  // namespace hopsweep::client
