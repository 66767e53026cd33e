#include "client/serve/live_board.h"

namespace hopsweep::serve {

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

nlohmann::ordered_json ToJson(const SweepLiveState& s) {
  auto optional = [](const auto& v) -> nlohmann::ordered_json { return v ? nlohmann::ordered_json(*v) : nullptr; };
  return {{"id", s.sweep_id},
          {"name", s.name},
          {"state", protocol::Name(s.state)},
          {"total", s.total},
          {"done", s.done},
          {"failed", s.failed},
          {"duplicates", s.duplicates},
          {"refused_samples", s.refused_samples},
          {"recomputed_samples", s.duplicates + s.refused_samples},
          {"quarantined_jobs", s.quarantined_jobs},
          {"workers_alive", optional(s.workers_alive)},
          {"samples_per_s", optional(s.samples_per_s)},
          {"eta_s", optional(s.eta_s)},
          {"message", s.message},
          {"source", s.source == ProgressSource::kLive ? "live" : "database"},
          {"received_at", s.received_at_s},
          {"version", s.version}};
}

void LiveBoard::Publish(SweepLiveState state) {
  std::lock_guard lock(mutex_);
  auto it = states_.find(state.sweep_id);
  if (it != states_.end()) {
    const SweepLiveState& old = it->second;
    const bool old_live_fresh = old.source == ProgressSource::kLive && state.received_at_s - old.received_at_s < kLiveFreshS;
    if (state.source == ProgressSource::kDatabase && old_live_fresh) return;
    // Nothing new: no wake-up (a stream sends on change, and its own heartbeat otherwise).
    if (old.done == state.done && old.failed == state.failed && old.state == state.state &&
        old.source == state.source && old.message == state.message && old.samples_per_s == state.samples_per_s &&
        old.workers_alive == state.workers_alive && old.duplicates == state.duplicates &&
        old.refused_samples == state.refused_samples) {
      return;
    }
    state.version = old.version + 1;
  } else {
    state.version = 1;
  }
  states_[state.sweep_id] = std::move(state);
  ++changes_;
  changed_.notify_all();
}

std::optional<SweepLiveState> LiveBoard::Latest(const std::string& sweep_id) const {
  std::lock_guard lock(mutex_);
  const auto it = states_.find(sweep_id);
  if (it == states_.end()) return std::nullopt;
  return it->second;
}

std::vector<SweepLiveState> LiveBoard::All() const {
  std::lock_guard lock(mutex_);
  std::vector<SweepLiveState> out;
  for (const auto& [id, s] : states_) out.push_back(s);
  return out;
}

bool LiveBoard::HasFreshLive(const std::string& sweep_id) const {
  std::lock_guard lock(mutex_);
  const auto it = states_.find(sweep_id);
  return it != states_.end() && it->second.source == ProgressSource::kLive &&
         UnixNow() - it->second.received_at_s < kLiveFreshS;
}

std::uint64_t LiveBoard::WaitChange(std::uint64_t seen, std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return changes_ != seen || shutdown_; });
  return changes_;
}

std::uint64_t LiveBoard::changes() const {
  std::lock_guard lock(mutex_);
  return changes_;
}

void LiveBoard::Shutdown() {
  std::lock_guard lock(mutex_);
  shutdown_ = true;
  changed_.notify_all();
}

bool LiveBoard::shut_down() const {
  std::lock_guard lock(mutex_);
  return shutdown_;
}

void LiveBoard::Watch(const std::string& sweep_id, int delta) {
  std::lock_guard lock(mutex_);
  if ((watchers_[sweep_id] += delta) <= 0) watchers_.erase(sweep_id);
}

std::vector<std::string> LiveBoard::Watched() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [id, n] : watchers_) out.push_back(id);
  return out;
}

}  // namespace hopsweep::serve
