#include "client/serve/live_board.h"

namespace hopsweep::serve {

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

nlohmann::ordered_json ToJson(const SweepLiveState& s) {
  const protocol::Progress& p = s.progress;
  auto live_only = [&](const auto& v) -> nlohmann::ordered_json { return s.live() ? nlohmann::ordered_json(v) : nullptr; };
  return {{"id", p.sweep_id},
          {"name", p.name},
          {"state", protocol::Name(p.state)},
          {"total", p.total},
          {"done", p.done},
          {"failed", p.failed},
          {"duplicates", p.duplicates},
          {"refused_samples", p.refused_samples},
          {"recomputed_samples", p.duplicates + p.refused_samples},
          {"quarantined_jobs", p.quarantined_jobs},
          {"workers_alive", live_only(p.workers_alive)},
          {"samples_per_s", live_only(p.samples_per_s)},
          {"eta_s", live_only(p.eta_s)},
          {"message", p.message},
          {"source", s.source == ProgressSource::kLive ? "live" : "database"},
          {"received_at", s.received_at_s},
          {"version", s.version}};
}

void LiveBoard::Publish(SweepLiveState state) {
  std::lock_guard lock(mutex_);
  const std::string id = state.progress.sweep_id;
  auto it = states_.find(id);
  if (it != states_.end()) {
    const SweepLiveState& old = it->second;
    const bool old_live_fresh = old.live() && state.received_at_s - old.received_at_s < kLiveFreshS;
    if (!state.live() && old_live_fresh) return;
    // Nothing new: no wake-up (a stream sends on change, and its own heartbeat otherwise).
    const protocol::Progress &a = old.progress, &b = state.progress;
    if (a.done == b.done && a.failed == b.failed && a.state == b.state && old.source == state.source &&
        a.message == b.message && a.samples_per_s == b.samples_per_s && a.workers_alive == b.workers_alive &&
        a.duplicates == b.duplicates && a.refused_samples == b.refused_samples) {
      return;
    }
    state.version = old.version + 1;
  } else {
    state.version = 1;
  }
  states_[id] = std::move(state);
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
  return it != states_.end() && it->second.live() && UnixNow() - it->second.received_at_s < kLiveFreshS;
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
