#include "core/protocol/states.h"

#include "core/model/enum_names.h"
#include "core/protocol/roles.h"

namespace hopsweep::protocol {
namespace {

using model::EnumNames;
using model::NameIn;
using model::ParseIn;

constexpr EnumNames<SweepState, 5> kSweepStates = {{
    {SweepState::kRunning, "running"},
    {SweepState::kDone, "done"},
    {SweepState::kCancelled, "cancelled"},
    {SweepState::kHeld, "held"},
    {SweepState::kIncomplete, "incomplete"},
}};

constexpr EnumNames<ControlCommand, 7> kCommands = {{
    {ControlCommand::kSubmit, "submit"},
    {ControlCommand::kCancel, "cancel"},
    {ControlCommand::kList, "list"},
    {ControlCommand::kStatus, "status"},
    {ControlCommand::kQuery, "query"},
    {ControlCommand::kRetry, "retry"},
    {ControlCommand::kRecordDesign, "record-design"},
}};

constexpr EnumNames<Role, 5> kRoles = {{
    {Role::kCoordinator, "coordinator"},
    {Role::kWorker, "worker"},
    {Role::kClient, "client"},
    {Role::kViewer, "viewer"},
    {Role::kAdmin, "admin"},
}};

// Named in text only: on the wire and in the store a role is its number (ParseSampleRole).
constexpr EnumNames<SampleRole, 3> kSampleRoles = {{
    {SampleRole::kGridPoint, "grid_point"},
    {SampleRole::kEvaluation, "evaluation"},
    {SampleRole::kOptimum, "optimum"},
}};

}  // namespace

std::string_view Name(Role role) { return NameIn(kRoles, role); }
std::optional<Role> ParseRole(std::string_view name) { return ParseIn(kRoles, name); }

std::string_view Name(SweepState state) { return NameIn(kSweepStates, state); }
std::optional<SweepState> ParseSweepState(std::string_view name) { return ParseIn(kSweepStates, name); }

std::string_view Name(SampleRole role) {
  return NameIn(kSampleRoles, role);
}

std::optional<SampleRole> ParseSampleRole(std::uint8_t value) {
  if (value > static_cast<std::uint8_t>(SampleRole::kOptimum)) return std::nullopt;
  return static_cast<SampleRole>(value);
}

std::string_view Name(ControlCommand command) { return NameIn(kCommands, command); }
std::optional<ControlCommand> ParseControlCommand(std::string_view name) { return ParseIn(kCommands, name); }

}  // namespace hopsweep::protocol
