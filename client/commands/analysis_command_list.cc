#include <array>

#include "client/commands/analysis_commands.h"

namespace hopsweep::client {

std::span<const CommandDef> AnalysisCommands() {
  static constexpr std::array kCommands = {
      CommandDef{"optimum", [](CLI::App& sub) { return AddOptimum(sub, &RunStoredOptima); }},
      CommandDef{"errors", &AddErrors},
      CommandDef{"fit", &AddFit},
#if HOPSWEEP_WITH_PLOTS
      CommandDef{"plot", &AddPlot},
      CommandDef{"report", &AddReport},
#endif
      CommandDef{"predict", &AddPredict},
  };
  return kCommands;
}

}  // namespace hopsweep::client
