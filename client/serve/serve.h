#pragma once

#include <iosfwd>
#include <string>

#include "client/serve/server_limits.h"

// `hopsweep serve --db FILE [--listen 127.0.0.1:8080]`: the live web dashboard (docs/dashboard.md).
// Reads the database read-only (alongside a running coordinator); with a DDS domain it also
// follows the coordinator's progress and workers; with --allow-control it submits and cancels
// sweeps for requests that carry the bearer token.

namespace hopsweep::serve {

struct ServeOptions {
  std::string db;
  std::string listen = "127.0.0.1:8080";  // port 0: any free port
  bool allow_control = false;
  std::string token_file;  // --allow-control: the token's first line; empty: a new random token, printed
  std::string dds_profile;
  std::string identity;     // a viewer's (read-only) or a client's identity on a secured domain
  int domain = -1;          // < 0: $HOPSWEEP_DOMAIN; no live progress when neither is set nor a profile given
  bool no_live = false;     // --no-live: never join DDS
  double timeout_s = 10;    // control requests to the coordinator
  ServerLimits limits;
};

// Serves until SIGINT or SIGTERM; writes the address (and a new token) to `out` at once. Throws
// UserError for options that cannot be served (a missing database, a token file without
// --allow-control, an address that cannot be bound). The flags: client/commands/serve_command.cc.
int Serve(const ServeOptions& options, std::ostream& out);

}  // namespace hopsweep::serve
