#pragma once

#include <iosfwd>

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

int RunSample(const SampleCommand& command, std::ostream& out);
int RunOptimum(const OptimumCommand& command, std::ostream& out);

}  // namespace hopsweep::client
