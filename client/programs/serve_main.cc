#include <array>
#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/command_table.h"

// hopsweep-serve: the web dashboard (client/serve/), started by the `hopsweep` front end with
// the user's argv. A program of its own so that no other command loads the HTTP server.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr auto kCommands = CommandTable<Program::kServe>();
  return RunCommands(Program::kServe, kCommands, argc, argv, std::cout, std::cerr);
}
