#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/core_commands.h"

// hopsweep, the front end: the science core's commands in-process; the others are handed to
// hopsweep-sweeps, hopsweep-analysis or hopsweep-serve (client/cli/command_table.cc), so that
// `hopsweep sample` never loads Fast DDS, PLplot or SuiteSparse.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  return RunCommands(Program::kHopsweep, CoreCommands(), argc, argv, std::cout, std::cerr);
}
