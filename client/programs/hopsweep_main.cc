#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/command_table.h"

// hopsweep, the front end: the science core's commands in-process; the others are handed to
// hopsweep-sweeps, hopsweep-analysis or hopsweep-serve (client/commands/command_table.inc), so that
// `hopsweep sample` never loads Fast DDS, PLplot or SuiteSparse.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr auto kCommands = CommandTable<Program::kHopsweep>();
  return RunCommands(Program::kHopsweep, kCommands, argc, argv, std::cout, std::cerr);
}
