#include <array>
#include <iostream>

#include "client/cli/runner.h"
#include "client/commands/serve_command.h"

// hopsweep-serve: the web dashboard (client/serve/), started by the `hopsweep` front end with
// the user's argv. A program of its own so that no other command loads the HTTP server.
int main(int argc, char** argv) {
  using namespace hopsweep::client;
  static constexpr std::array<CommandDef, 1> kCommands = {{{"serve", &AddServe}}};
  return RunCommands(Program::kServe, kCommands, argc, argv, std::cout, std::cerr);
}
