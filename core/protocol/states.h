#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

// The enums that travel between processes and into the results database. In memory they are
// always these enums; their names are the strings used at the edges (SQL text columns, JSON,
// CSV, HTTP), converted by the one Name/Parse pair of each. On the wire they travel as their
// numeric values (idl/wire.cc), which are fixed: never renumber, only append.

namespace hopsweep::protocol {

enum class SweepState : std::uint8_t {
  kRunning = 0,
  kDone = 1,       // every point is stored
  kCancelled = 2,  // stopped by its owner (or an admin); never scheduled again
  kHeld = 3,       // its stored spec no longer validates (an upgrade, a lower --max-points): kept,
                   // not scheduled, its reason in the message
  kIncomplete = 4, // every job ended, but quarantined jobs' points are missing (said in its
                   // message); `hopsweep retry` runs them again, late results can still fill them
};

std::string_view Name(SweepState state);
std::optional<SweepState> ParseSweepState(std::string_view name);
// Running sweeps are scheduled; every other state has ended (workers drop its jobs).
inline bool HasEnded(SweepState state) { return state != SweepState::kRunning; }

// What a sample of a result batch is.
enum class SampleRole : std::uint8_t {
  kGridPoint = 0,   // the point [begin + offset] of the grid
  kEvaluation = 1,  // one of the samples an adaptive search took for cell [begin + offset]
  kOptimum = 2,     // the sample at that search's optimum: what the cell's point records
};

std::string_view Name(SampleRole role);
std::optional<SampleRole> ParseSampleRole(std::uint8_t value);

// What a client asks the coordinator.
enum class ControlCommand : std::uint8_t {
  kSubmit = 0,  // argument: the spec TOML; sweep_id: the spec's source name
  kCancel = 1,
  kList = 2,
  kStatus = 3,  // sweep_id empty: every sweep in memory
  kQuery = 4,   // argument: the --where filter
  kRetry = 5,   // runs the sweep's quarantined jobs again
  kRecordDesign = 6,  // argument: a design spec's TOML, recorded in the database's designs
};

std::string_view Name(ControlCommand command);
std::optional<ControlCommand> ParseControlCommand(std::string_view name);

}  // namespace hopsweep::protocol
