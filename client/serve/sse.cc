#include "client/serve/sse.h"

#include <algorithm>
#include <chrono>
#include <map>

namespace hopsweep::serve {

std::string SseEvent(const std::string& event, const std::string& data, std::uint64_t id) {
  return "event: " + event + "\nid: " + std::to_string(id) + "\ndata: " + data + "\n\n";
}

void RunLiveStream(const LiveBoard& board, const LiveStreamOptions& o, const ChunkWriter& write) {
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.max_duration_s));
  const auto heartbeat = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.heartbeat_s));
  if (!write("retry: " + std::to_string(o.retry_ms) + "\n\n")) return;
  std::map<std::string, std::uint64_t> sent;  // sweep id -> version sent
  std::uint64_t seen = 0, events = 0;
  auto last_write = Clock::now();
  for (;;) {
    seen = board.changes();
    bool finished = !o.sweep_ids.empty();
    std::vector<SweepLiveState> states;
    if (o.sweep_ids.empty()) {
      states = board.All();
    } else {
      for (const std::string& id : o.sweep_ids) {
        if (auto s = board.Latest(id)) states.push_back(std::move(*s));
      }
    }
    for (const SweepLiveState& s : states) {
      finished = finished && protocol::HasEnded(s.progress.state);
      std::uint64_t& version = sent[s.progress.sweep_id];
      if (version == s.version) continue;
      version = s.version;
      if (!write(SseEvent("progress", ToJson(s).dump(), ++events))) return;
      last_write = Clock::now();
    }
    if (!o.sweep_ids.empty() && states.size() < o.sweep_ids.size()) finished = false;
    if ((o.end_when_finished && finished) || board.shut_down() || Clock::now() >= end) return;
    const auto deadline = std::min(end, last_write + heartbeat);
    if (board.WaitChange(seen, deadline) == seen && Clock::now() >= last_write + heartbeat) {
      if (!write(": heartbeat\n\n")) return;
      last_write = Clock::now();
    }
  }
}

}  // namespace hopsweep::serve
