#include <array>

#include "client/commands/analysis_commands.h"

namespace hopsweep::client {

std::span<const CommandDef> AnalysisCommands() {
  static constexpr std::array<CommandDef, 6> kCommands = {{
      {"optimum", [](CLI::App& sub) { return AddOptimum(sub, &RunStoredOptima); }},
      {"errors", &AddErrors},
      {"fit", &AddFit},
      {"plot", &AddPlot},
      {"report", &AddReport},
      {"predict", &AddPredict},
  }};
  return kCommands;
}

}  // namespace hopsweep::client
