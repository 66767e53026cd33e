#pragma once

#include <string>
#include <vector>

#include "client/serve/http_types.h"
#include "client/serve/live_board.h"

// Server-Sent Events from the LiveBoard: one "progress" event (data: the JSON of
// SweepLiveState) whenever a watched sweep's state changes, a comment line as heartbeat when
// nothing did, and "retry:" so a dropped browser reconnects. A stream ends when its client
// goes, after max_duration_s (bounding how long one client holds a server thread), when the
// board shuts down, or, for one sweep, once its final state (done/cancelled) has been sent.

namespace hopsweep::serve {

// "event: EVENT\nid: ID\ndata: DATA\n\n"; DATA must be one line (JSON dumps are).
std::string SseEvent(const std::string& event, const std::string& data, std::uint64_t id);

struct LiveStreamOptions {
  std::vector<std::string> sweep_ids;  // the sweeps to report; empty: every sweep on the board
  bool end_when_finished = true;       // one sweep: close after its final state
  double max_duration_s = 300;
  double heartbeat_s = 10;
  int retry_ms = 2000;
};

void RunLiveStream(const LiveBoard& board, const LiveStreamOptions& options, const ChunkWriter& write);

}  // namespace hopsweep::serve
