#include "client/cli/command_table.h"

#include "core/protocol/enum_names.h"

namespace hopsweep::client {
namespace {
constexpr protocol::EnumNames<Program, 5> kPrograms = {{
    {Program::kHopsweep, "hopsweep"},
    {Program::kSweeps, "hopsweep-sweeps"},
    {Program::kAnalysis, "hopsweep-analysis"},
    {Program::kServe, "hopsweep-serve"},
    {Program::kResults, "hopsweep-results"},
}};
}  // namespace

std::string_view ProgramName(Program program) { return protocol::NameIn(kPrograms, program); }

}  // namespace hopsweep::client
