#include "client/cli/cli.h"
#include "client/cli/runner.h"
#include "client/commands/command_table.h"

namespace hopsweep::client {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  // Every command of the table in this process (each in the form of its last program).
  static constexpr auto kCommands = CommandTable<Program::kHopsweep, true>();
  return RunCommands(Program::kHopsweep, kCommands, argc, argv, out, err);
}

}  // namespace hopsweep::client
