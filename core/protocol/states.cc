#include "core/protocol/states.h"

#include "core/protocol/roles.h"

#include <array>
#include <utility>

namespace hopsweep::protocol {
namespace {

constexpr std::array<std::pair<SweepState, std::string_view>, 5> kSweepStates = {{
    {SweepState::kRunning, "running"},
    {SweepState::kDone, "done"},
    {SweepState::kCancelled, "cancelled"},
    {SweepState::kHeld, "held"},
    {SweepState::kIncomplete, "incomplete"},
}};

constexpr std::array<std::pair<ControlCommand, std::string_view>, 6> kCommands = {{
    {ControlCommand::kSubmit, "submit"},
    {ControlCommand::kCancel, "cancel"},
    {ControlCommand::kList, "list"},
    {ControlCommand::kStatus, "status"},
    {ControlCommand::kQuery, "query"},
    {ControlCommand::kRetry, "retry"},
}};

template <typename Enum, std::size_t N>
std::string_view NameIn(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "unknown";
}

template <typename Enum, std::size_t N>
std::optional<Enum> ParseIn(const std::array<std::pair<Enum, std::string_view>, N>& table,
                            std::string_view name) {
  for (const auto& [e, n] : table) {
    if (n == name) return e;
  }
  return std::nullopt;
}

constexpr std::array<std::pair<Role, std::string_view>, 5> kRoles = {{
    {Role::kCoordinator, "coordinator"},
    {Role::kWorker, "worker"},
    {Role::kClient, "client"},
    {Role::kViewer, "viewer"},
    {Role::kAdmin, "admin"},
}};

}  // namespace

std::string_view Name(Role role) { return NameIn(kRoles, role); }
std::optional<Role> ParseRole(std::string_view name) { return ParseIn(kRoles, name); }

std::string_view Name(SweepState state) { return NameIn(kSweepStates, state); }
std::optional<SweepState> ParseSweepState(std::string_view name) { return ParseIn(kSweepStates, name); }

std::string_view Name(SampleRole role) {
  switch (role) {
    case SampleRole::kGridPoint: return "grid_point";
    case SampleRole::kEvaluation: return "evaluation";
    case SampleRole::kOptimum: return "optimum";
  }
  return "unknown";
}

std::optional<SampleRole> ParseSampleRole(std::uint8_t value) {
  if (value > static_cast<std::uint8_t>(SampleRole::kOptimum)) return std::nullopt;
  return static_cast<SampleRole>(value);
}

std::string_view Name(ControlCommand command) { return NameIn(kCommands, command); }
std::optional<ControlCommand> ParseControlCommand(std::string_view name) { return ParseIn(kCommands, name); }

}  // namespace hopsweep::protocol
