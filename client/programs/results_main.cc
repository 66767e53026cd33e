#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/command_table.h"

// hopsweep-results: the commands that read a results database directly (query --db, list --db,
// export), started by the `hopsweep` front end with the user's argv. No DDS is linked: a
// one-cell query costs SQLite's start, not Fast DDS's.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr auto kCommands = CommandTable<Program::kResults>();
  return RunCommands(Program::kResults, kCommands, argc, argv, std::cout, std::cerr);
}
