#pragma once

#include <atomic>
#include <string>

#include "client/serve/library_assets.h"
#include "client/serve/live_board.h"
#include "client/serve/live_progress.h"
#include "client/serve/server_limits.h"
#include "client/serve/store_pool.h"
#include "client/serve/views_cache.h"

// What every handler of the dashboard works with: the database, the views cache, the live
// board, the DDS link (null without a domain), the limits and the control settings. Owned by
// Serve (serve.cc); handlers only borrow it.

namespace hopsweep::serve {

struct ControlSettings {
  bool allowed = false;  // --allow-control
  std::string token;     // the bearer token submit and cancel need
};

struct ServeContext {
  StorePool& store;
  ViewsCache& views;
  LiveBoard& board;
  LiveLink* live = nullptr;
  ServerLimits limits;
  ControlSettings control;
  std::string listen_host;            // what --listen bound, for the Host check
  std::atomic<int> live_clients{0};   // open event streams
  const LibraryAssets* libraries = nullptr;  // Debian's plotting libraries (none: static figures only)
};

}  // namespace hopsweep::serve
