#pragma once

#include <CLI/CLI.hpp>
#include <array>

#include "client/cli/command_list.h"

// The command table (command_table.inc) for one program, resolved at compile time: each row
// names its command's AddX only for the programs that run it, so a program links the code of
// its own commands and no other (the front end loads neither Fast DDS nor PLplot).

namespace hopsweep::client {

#define HOPSWEEP_COMMAND(name, help, program, add) Registered add(CLI::App& subcommand);
#define HOPSWEEP_COMMAND_ALSO(name, help, program, add, also, add_also) \
  Registered add(CLI::App& subcommand);                                \
  Registered add_also(CLI::App& subcommand);
#include "client/commands/command_table.inc"
#undef HOPSWEEP_COMMAND
#undef HOPSWEEP_COMMAND_ALSO

// Every command, with what runs it in `self` (null: handed to its program). With `every`, all
// commands run in this one process, each in the form of its last program (RunCli).
template <Program self, bool every = false>
consteval auto CommandTable() {
#define HOPSWEEP_COMMAND(name, help, program, add) \
  CommandDef{#name, help, Program::program, every || Program::program == self ? &add : nullptr},
#define HOPSWEEP_COMMAND_ALSO(name, help, program, add, also, add_also)                      \
  CommandDef{#name, help, Program::program,                                                  \
             every || Program::also == self ? &add_also : Program::program == self ? &add : nullptr},
  return std::array{
#include "client/commands/command_table.inc"
  };
#undef HOPSWEEP_COMMAND
#undef HOPSWEEP_COMMAND_ALSO
}

}  // namespace hopsweep::client
