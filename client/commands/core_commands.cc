#include "client/commands/core_commands.h"

#include <array>

namespace hopsweep::client {

std::span<const CommandDef> CoreCommands() {
  static constexpr std::array<CommandDef, 4> kCommands = {{
      {"sample", &AddSample},
      {"optimum", [](CLI::App& sub) { return AddOptimum(sub, nullptr); }},
      {"curve", &AddCurve},
      {"plan", &AddPlan},
  }};
  return kCommands;
}

}  // namespace hopsweep::client
