#include "client/cli/command_table.h"


namespace hopsweep::client {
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

}  // namespace hopsweep::client
