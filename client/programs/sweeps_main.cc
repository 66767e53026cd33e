#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/command_table.h"
#include "idl/participant.h"

// hopsweep-sweeps: the commands that talk to a coordinator over DDS, and `run`, started by the
// `hopsweep` front end with the user's argv.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr auto kCommands = CommandTable<Program::kSweeps>();
  return hopsweep::dds::FinishProcess(RunCommands(Program::kSweeps, kCommands, argc, argv, std::cout, std::cerr));
}
