#pragma once

#include <CLI/CLI.hpp>
#include <string>

// Where to find the coordinator over DDS, as flags. Plain settings (no DDS is linked here): a
// program that only reads a database still parses them, so that `query ID --db DB --timeout 5`
// means the same in every program.

namespace hopsweep::client {

struct DdsOptions {
  int domain = -1;             // -1: $HOPSWEEP_DOMAIN, then 0
  std::string profile;         // empty: $HOPSWEEP_DDS_PROFILE, then deploy/dds/hopsweep-local.xml
  double timeout_s = 10.0;     // bounded wait for the coordinator
  std::string identity;        // identity folder; empty: $HOPSWEEP_IDENTITY; "none": unsecured
};

// --domain, --dds-profile, --timeout, --identity. `run` has no --identity: its processes are
// unsecured, or secured by identities of its own.
void AddDdsOptions(CLI::App& subcommand, DdsOptions& dds, bool with_identity = true);

}  // namespace hopsweep::client
