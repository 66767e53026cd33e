#include <CLI/CLI.hpp>
#include <memory>

#include "client/cli/command_list.h"

#include "client/serve/serve.h"

// hopsweep serve: its flags into serve::ServeOptions, then serve::Serve (client/serve/serve.cc).

namespace hopsweep::client {

Registered AddServe(CLI::App& subcommand) {
  auto command = std::make_shared<serve::ServeOptions>();
  serve::ServeOptions& c = *command;
  CLI::App* serve = &subcommand;
  serve->add_option("--db", c.db, "results database (read only)")->required();
  serve->add_option("--listen", c.listen, "HOST:PORT to listen on (default 127.0.0.1:8080; port 0: any free)");
  serve->add_flag("--allow-control", c.allow_control, "let the page submit and cancel sweeps, with a bearer token");
  serve->add_option("--token-file", c.token_file, "with --allow-control: read the token from this file's first line");
  serve->add_option("--domain", c.domain, "DDS domain of the coordinator (default $HOPSWEEP_DOMAIN): live progress");
  serve->add_option("--dds-profile", c.dds_profile, "Fast DDS XML profile file");
  serve->add_flag("--no-live", c.no_live, "never join DDS: progress from the database only");
  serve->add_option("--timeout", c.timeout_s, "seconds to wait for the coordinator's answer (default 10)");
  serve->add_option("--threads", c.limits.threads, "HTTP threads (default 16)");
  serve->add_option("--max-live-clients", c.limits.max_live_clients, "open live views at once (default 8)");
  serve->add_option("--cache-sweeps", c.limits.cache_sweeps, "sweeps whose tables and plots are kept (default 4)");
  serve->add_option("--recompute-interval", c.limits.recompute_interval_s,
                    "s between recomputations of a running sweep's tables and plots (default 5)");
  serve->add_option("--identity", c.identity,
                    "identity folder on a secured domain (default $HOPSWEEP_IDENTITY; none: unsecured)");
  Registered registered = Bind(command, serve::Serve);
  registered.streams = true;  // prints its address at once, then serves until stopped
  return registered;
}

}  // namespace hopsweep::client
