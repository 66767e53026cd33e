#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/command_table.h"

// hopsweep-analysis: the commands on stored sweeps (optimum ID, errors, fit, plot, report,
// predict), started by the `hopsweep` front end with the user's argv.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr auto kCommands = CommandTable<Program::kAnalysis>();
  return RunCommands(Program::kAnalysis, kCommands, argc, argv, std::cout, std::cerr);
}
