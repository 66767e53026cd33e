#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/protocol/messages.h"

// The newest known progress of each sweep, from the coordinator's progress topic (live) or,
// without one, from the database's counts; event streams wait here for the next change. No
// DDS and no SQL in here: live_progress.cc and the views cache publish, SSE handlers read.

namespace hopsweep::serve {

enum class ProgressSource { kLive, kDatabase };

// A sweep's progress is the coordinator's own record, as it came (live), or the database's row
// and counts in the same record, whose workers_alive, samples_per_s and eta_s are then unknown.
struct SweepLiveState {
  protocol::Progress progress;
  ProgressSource source = ProgressSource::kDatabase;
  double received_at_s = 0;  // unix time, s
  std::uint64_t version = 0; // increases at every publish of this sweep (set by the board)

  bool live() const { return source == ProgressSource::kLive; }
};

nlohmann::ordered_json ToJson(const SweepLiveState& state);

class LiveBoard {
 public:
  // A database state never replaces a live one younger than this: the coordinator's counts run
  // ahead of the committed ones (it commits in groups of ~0.25 s).
  static constexpr double kLiveFreshS = 3.0;

  void Publish(SweepLiveState state);
  std::optional<SweepLiveState> Latest(const std::string& sweep_id) const;
  std::vector<SweepLiveState> All() const;
  // Whether a live message arrived for the sweep within kLiveFreshS.
  bool HasFreshLive(const std::string& sweep_id) const;

  // Waits until the board's change counter differs from `seen` (any sweep changed), the
  // deadline passes, or Shutdown(); returns the counter.
  std::uint64_t WaitChange(std::uint64_t seen, std::chrono::steady_clock::time_point deadline) const;
  std::uint64_t changes() const;
  void Shutdown();
  bool shut_down() const;

  // Sweeps someone watches (an open event stream), so the database poller knows what to read.
  void Watch(const std::string& sweep_id, int delta);
  std::vector<std::string> Watched() const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::map<std::string, SweepLiveState> states_;
  std::map<std::string, int> watchers_;
  std::uint64_t changes_ = 0;
  bool shutdown_ = false;
};

double UnixNow();

}  // namespace hopsweep::serve
