#include "client/cli/runner.h"

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "client/cli/programs.h"
#include "core/model/user_error.h"

namespace hopsweep::client {
namespace {

const CommandDef* Find(std::span<const CommandDef> commands, std::string_view name) {
  for (const CommandDef& def : commands) {
    if (def.name == name) return &def;
  }
  return nullptr;
}

// A command of the table that runs in another program; registered only so that --help lists it.
Registered Elsewhere(CLI::App& subcommand, Program program) {
  subcommand.allow_extras();
  return {nullptr, [program]() -> std::optional<Program> { return program; }, false};
}

// Runs the command in `program` instead; returns only when that cannot be started.
int Hand(Program program, int argc, const char* const* argv, std::ostream& err) {
  const std::string why = ExecProgram(std::string(ProgramName(program)), argc, argv);
  err << "hopsweep: internal error: " << why << "\n";
  return 1;
}

// Runs the parsed command; each one renders into a buffer first, so that a failure never leaves
// a partial output.
int Run(const Registered& command, std::ostream& out, std::ostream& err) {
  try {
    if (command.streams) return command.run(out);
    std::ostringstream buffer;
    const int code = command.run(buffer);
    out << buffer.str();
    return code;
  } catch (const UserError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "hopsweep: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int RunCommands(Program self, std::span<const CommandDef> commands, int argc, const char* const* argv,
                std::ostream& out, std::ostream& err) {
  // A command another program runs goes there before anything is parsed (or loaded).
  if (argc >= 2) {
    const CommandDef* def = Find(commands, argv[1]);
    if (def && !def->add && def->program != self) return Hand(def->program, argc, argv, err);
  }
  CLI::App app("hopsweep: energy-optimal gaits of one-legged hopping robots", "hopsweep");
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, Registered>> registered;
  for (const CommandDef& def : commands) {
    CLI::App* subcommand = app.add_subcommand(std::string(def.name), std::string(def.description));
    registered.emplace_back(subcommand, def.add ? def.add(*subcommand) : Elsewhere(*subcommand, def.program));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  }
  for (const auto& [subcommand, command] : registered) {
    if (!subcommand->parsed()) continue;
    if (command.elsewhere) {
      if (const std::optional<Program> program = command.elsewhere(); program && *program != self) {
        return Hand(*program, argc, argv, err);
      }
    }
    return Run(command, out, err);
  }
  return 0;
}

}  // namespace hopsweep::client
