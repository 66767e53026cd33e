#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "client/cli/command_table.h"

// How a program's commands are registered on the command line. Each command has one function
// that adds its flags to its subcommand and binds them to its Run (Bind below); a program passes
// the command table with the functions of the commands it runs (CommandDef), and runner.cc does
// the rest.

namespace hopsweep::client {

// A registered subcommand: what runs once CLI11 has parsed it.
struct Registered {
  // Writes the command's whole output to the stream and returns the exit code.
  std::function<int(std::ostream&)> run;
  // The program this parse must run in when it is not this one (e.g. `optimum ID` parsed by the
  // front end runs in hopsweep-analysis); nullopt: here.
  std::function<std::optional<Program>()> elsewhere;
  // Writes as it goes (a server): runs on the real output stream, not on a buffer.
  bool streams = false;
};

// A row of the command table (commands/command_table.inc) as one program sees it: `add`
// registers the command's flags on its subcommand (created by the runner with the name and the
// --help line) and returns what runs it; null when another program runs it (`program`).
struct CommandDef {
  std::string_view name;
  std::string_view description;  // the line --help shows
  Program program;               // where the command runs (this one, or handed there)
  Registered (*add)(CLI::App& subcommand);
};

// The Registered of a command whose options live in `command` (kept alive by the closure).
template <typename Command>
Registered Bind(std::shared_ptr<Command> command, int (*run)(const Command&, std::ostream&)) {
  return {[command, run](std::ostream& out) { return run(*command, out); }, {}, false};
}

}  // namespace hopsweep::client
