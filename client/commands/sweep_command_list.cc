#include <array>

#include "client/commands/sweep_commands.h"

namespace hopsweep::client {

std::span<const CommandDef> SweepCommands() {
  static constexpr std::array<CommandDef, 9> kCommands = {{
      {"submit", &AddSubmit},
      {"watch", &AddWatch},
      {"status", &AddStatus},
      {"list", &AddList},
      {"cancel", &AddCancel},
      {"retry", &AddRetry},
      {"query", &AddQuery},
      {"run", &AddRun},
      {"certs", &AddCerts},
  }};
  return kCommands;
}

}  // namespace hopsweep::client
