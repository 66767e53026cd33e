#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>

#include "client/cli/command_list.h"
#include "client/cli/dds_options.h"
#include "core/spec/sweep_spec.h"

// The commands that talk to a coordinator over DDS (or read its database directly with --db),
// and `run`, which embeds one: what hopsweep-sweeps runs.

namespace hopsweep::client {

struct SweepCommand {          // submit, watch, status, list, cancel, retry, query
  std::string spec_path;
  std::string sweep_id;
  std::string where;
  std::string format = "table";
  std::string db;              // read this database directly instead of asking the coordinator
  std::uint64_t max_points = spec::kMaxPointsEver;
  bool json = false;
  DdsOptions dds;
};

// The spec file's text, as sent to a coordinator (submit, run).
std::string ReadSpecText(const std::string& path);

int RunSubmit(const SweepCommand& command, std::ostream& out);
int RunWatch(const SweepCommand& command, std::ostream& out);
int RunStatus(const SweepCommand& command, std::ostream& out);
int RunList(const SweepCommand& command, std::ostream& out);
int RunCancel(const SweepCommand& command, std::ostream& out);
int RunRetry(const SweepCommand& command, std::ostream& out);
int RunQuery(const SweepCommand& command, std::ostream& out);

// `watch` of a sweep that ended incomplete (quarantined jobs' points missing) exits with this
// code, as `run` does when points are missing: 0 is every point stored, 2 a command error.
inline constexpr int kExitIncomplete = 3;

// hopsweep run: an embedded coordinator and N local worker processes for one sweep.
struct RunCommand {
  std::string spec_path;
  int workers = 2;
  int threads_per_worker = 1;
  std::string db = "hopsweep.db";
  std::uint64_t max_points = spec::kMaxPointsEver;
  double lease_s = 30.0;
  bool secure = false;         // DDS-Security with throw-away identities of this run only
  bool json = false;           // a design (RunDesignOnFleet): its result as one JSON object
  DdsOptions dds;
};

int RunSweep(const RunCommand& command, std::ostream& out);

// `run DESIGN` and `design DESIGN --db FILE`: a design spec ([design], docs/design.md) on an
// embedded coordinator and local workers, every evaluation an adaptive sweep in the database.
int RunDesignOnFleet(const RunCommand& command, std::ostream& out);

}  // namespace hopsweep::client
