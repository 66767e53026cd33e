#pragma once

#include <CLI/CLI.hpp>

#include "client/cli/command_list.h"

// `hopsweep serve --db FILE [--listen 127.0.0.1:8080]`: the live web dashboard (docs/dashboard.md),
// run by the program hopsweep-serve (programs/serve_main.cc).

namespace hopsweep::client {

// Adds the flags of `serve` to its subcommand; what runs is serve::Serve.
Registered AddServe(CLI::App& subcommand);

}  // namespace hopsweep::client
