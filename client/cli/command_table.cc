#include "client/cli/command_table.h"

#include <array>

namespace hopsweep::client {
namespace {

constexpr std::array kCommands = {
    CommandInfo{"sample", "Solve one passive gait and its energy bill", Program::kHopsweep},
    // `optimum ID --db DB` (a stored sweep's optima) runs in kAnalysis: optimum_command.cc.
    CommandInfo{"optimum", "Find the energy-optimal theta0 beside the paper's formulas", Program::kHopsweep},
    CommandInfo{"curve", "e_hat along a theta0 line, as in the paper's Fig. 3", Program::kHopsweep},
    CommandInfo{"plan", "Validate a sweep spec; print its size and jobs", Program::kHopsweep},
    CommandInfo{"submit", "Submit a sweep spec to the coordinator", Program::kSweeps},
    CommandInfo{"watch", "Follow a sweep's progress until it ends (exit 3: ended incomplete)", Program::kSweeps},
    CommandInfo{"status", "Coordinator, workers and sweeps now", Program::kSweeps},
    // list and query with --db read the database in hopsweep-results, else hand on to hopsweep-sweeps.
    CommandInfo{"list", "Every sweep with its counts", Program::kResults},
    CommandInfo{"cancel", "Cancel a running sweep", Program::kSweeps},
    CommandInfo{"retry", "Run an incomplete sweep's quarantined jobs again", Program::kSweeps},
    CommandInfo{"query", "A sweep's samples, filtered", Program::kResults},
    CommandInfo{"export", "Stream a stored sweep's samples as CSV or JSON lines, numbers exact", Program::kResults},
    CommandInfo{"run", "Run a sweep here: embedded coordinator + local workers, then exit", Program::kSweeps},
    CommandInfo{"certs", "Make the CAs and identities of a secured domain (docs/security.md)", Program::kSweeps},
    CommandInfo{"errors", "Table-1-style errors of the paper's formulas for every cell of a stored sweep",
                Program::kAnalysis},
    CommandInfo{"fit", "Fit a correction factor to a stored sweep's optima", Program::kAnalysis},
    CommandInfo{"plot", "Draw one figure of a stored sweep to PNG or SVG", Program::kAnalysis},
    CommandInfo{"report", "Write a self-contained HTML report of a sweep", Program::kAnalysis},
    CommandInfo{"predict", "theta0,opt predicted by a fit file at one robot", Program::kAnalysis},
    CommandInfo{"serve", "A live web dashboard of a results database", Program::kServe},
};

}  // namespace

std::string_view ProgramName(Program program) {
  switch (program) {
    case Program::kHopsweep: return "hopsweep";
    case Program::kSweeps: return "hopsweep-sweeps";
    case Program::kAnalysis: return "hopsweep-analysis";
    case Program::kServe: return "hopsweep-serve";
    case Program::kResults: return "hopsweep-results";
  }
  return "hopsweep";
}

std::span<const CommandInfo> Commands() { return kCommands; }

const CommandInfo* FindCommand(std::string_view name) {
  for (const CommandInfo& c : kCommands) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace hopsweep::client
