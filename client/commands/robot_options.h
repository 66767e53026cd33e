#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/model/params.h"

// The robot, motor, model and solver flags shared by `sample` and `optimum`, and their
// conversion into validated model parameters. Angles arrive in degrees.

namespace hopsweep::client {

struct RobotOptions {
  std::string model = "full";
  std::string touchdown = "matched";
  std::string integrator = "arkode";
  std::string method = "newton";
  model::HopperParams params;  // Defaults: the paper's Sec. V robot.
  double apex_height_m = 0.57;
  double vmax_V = 0.0;
  std::vector<CLI::Option*> defaultable;  // options that fall back to a default when absent
  CLI::Option* vmax_option = nullptr;
};

// Registers the shared flags on `command`, bound to `options`.
void AddRobotOptions(CLI::App& command, RobotOptions& options);

// Builds the parameters (throws model::ValidationError for a bad value) after parsing.
model::HopperParams ToParams(const RobotOptions& options);

// Names of the flags that were not given, i.e. whose paper default was used.
std::vector<std::string> DefaultsUsed(const RobotOptions& options);

}  // namespace hopsweep::client
