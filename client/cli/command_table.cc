#include "client/cli/command_table.h"

#include "core/model/enum_names.h"

namespace hopsweep::client {
namespace {
constexpr model::EnumNames<Program, 5> kPrograms = {{
    {Program::kHopsweep, "hopsweep"},
    {Program::kSweeps, "hopsweep-sweeps"},
    {Program::kAnalysis, "hopsweep-analysis"},
    {Program::kServe, "hopsweep-serve"},
    {Program::kResults, "hopsweep-results"},
}};
}  // namespace

std::string_view ProgramName(Program program) { return model::NameIn(kPrograms, program); }

}  // namespace hopsweep::client
