#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "client/robot_options.h"

// The `hopsweep` subcommands of the science core. Each returns the process exit code and
// writes its whole output only once it has been computed (never a partial output).

namespace hopsweep::client {

struct SampleCommand {
  RobotOptions robot;
  double theta0_deg = 0.0;
  bool json = false;
};

struct OptimumCommand {
  RobotOptions robot;
  bool json = false;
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
  std::uint64_t max_points = 100'000'000;
  bool json = false;
};

int RunPlan(const PlanCommand& command, std::ostream& out);
int RunCurve(const CurveCommand& command, std::ostream& out);
int RunSample(const SampleCommand& command, std::ostream& out);
int RunOptimum(const OptimumCommand& command, std::ostream& out);

}  // namespace hopsweep::client
