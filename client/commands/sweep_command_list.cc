#include <array>

#include "client/commands/sweep_commands.h"

namespace hopsweep::client {

std::span<const CommandDef> SweepCommands() {
  static constexpr std::array kCommands = {
      CommandDef{"submit", &AddSubmit},
      CommandDef{"watch", &AddWatch},
      CommandDef{"status", &AddStatus},
      CommandDef{"list", &AddList},
      CommandDef{"cancel", &AddCancel},
      CommandDef{"query", &AddQuery},
      CommandDef{"run", &AddRun},
#if HOPSWEEP_WITH_SECURITY
      CommandDef{"certs", &AddCerts},
#endif
  };
  return kCommands;
}

}  // namespace hopsweep::client
