#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/sweep_commands.h"
#include "idl/participant.h"

// hopsweep-sweeps: the commands that talk to a coordinator over DDS, and `run`, started by the
// `hopsweep` front end with the user's argv.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  return hopsweep::dds::FinishProcess(RunCommands(Program::kSweeps, SweepCommands(), argc, argv, std::cout, std::cerr));
}
