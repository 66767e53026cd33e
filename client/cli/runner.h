#pragma once

#include <iosfwd>
#include <span>

#include "client/cli/command_list.h"

// Runs one `hopsweep` command line in the program `self` with the command table `commands`
// (commands/command_table.h): a command with its `add` runs here, every other one is handed to
// its program with the same argv (programs.h), before or after parsing. Exit codes: 0 success; 2 bad input or a refused request
// (one "hopsweep: error: ..." line on `err`); 3 the computation finished but found no result;
// 1 an internal error.

namespace hopsweep::client {

int RunCommands(Program self, std::span<const CommandDef> commands, int argc, const char* const* argv,
                std::ostream& out, std::ostream& err);

}  // namespace hopsweep::client
