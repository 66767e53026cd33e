#include <vector>

#include "client/cli/cli.h"
#include "client/cli/runner.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/core_commands.h"
#include "client/commands/stored_commands.h"
#include "client/commands/sweep_commands.h"

namespace hopsweep::client {
namespace {

// Every command of every program; `optimum` with its stored form (the analysis program's).
std::vector<CommandDef> AllCommands() {
  std::vector<CommandDef> all;
  for (const CommandDef& def : CoreCommands()) {
    if (def.name != "optimum") all.push_back(def);
  }
  for (std::span<const CommandDef> defs : {AnalysisCommands(), SweepCommands()}) all.insert(all.end(), defs.begin(), defs.end());
  // query and list as hopsweep-sweeps has them (with or without --db); export is the results program's.
  for (const CommandDef& def : StoredCommands()) {
    if (def.name == "export") all.push_back(def);
  }
  return all;
}

}  // namespace

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  static const std::vector<CommandDef> all = AllCommands();
  return RunCommands(Program::kHopsweep, all, argc, argv, out, err);
}

}  // namespace hopsweep::client
