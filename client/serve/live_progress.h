#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/serve/live_board.h"
#include "core/protocol/control_bodies.h"

// The dashboard's one door to DDS: follows the coordinator's progress topic into a LiveBoard,
// asks the coordinator for its status (per-worker rows) and, with --allow-control, submits and
// cancels sweeps. Everything crossing this door is a plain struct or JSON text; no other file
// of client/serve includes a DDS header.

namespace hopsweep::serve {

struct LiveConfig {
  std::string dds_profile;  // empty: $HOPSWEEP_DDS_PROFILE, then deploy/dds/hopsweep-local.xml
  int domain = -1;          // < 0: $HOPSWEEP_DOMAIN, then 0
  double timeout_s = 10;    // a control request with no answer this long fails
  std::string identity;     // empty: $HOPSWEEP_IDENTITY, then unsecured; "none": unsecured
};

struct ControlOutcome {
  bool ok = false;
  std::string error;     // when not ok: the coordinator's words, or why none answered
  protocol::SubmitReply submitted;  // submit's reply, when ok
};

// Per-worker state from the coordinator's `status` reply.
struct WorkersView {
  bool available = false;       // a status reply was had and read
  std::string reason;           // when not: why ("no coordinator", a reply this build cannot read)
  std::vector<protocol::WorkerRow> workers;
  std::optional<std::uint32_t> workers_alive;
  // Results the coordinator refused or dropped, by cause, since it started; none without a reply.
  std::optional<protocol::IgnoredMessages> ignored_messages;
  double fetched_at_s = 0;      // unix time of the reply
};

class LiveLink {
 public:
  LiveLink(const LiveConfig& config, LiveBoard& board);  // throws dds::DdsError
  ~LiveLink();
  LiveLink(const LiveLink&) = delete;
  LiveLink& operator=(const LiveLink&) = delete;

  // origin: what the coordinator's error messages call the spec ("FILE:LINE: ...").
  ControlOutcome Submit(const std::string& origin, const std::string& spec_text);
  ControlOutcome Cancel(const std::string& sweep_id);
  // The newest status the background refresh has (every ~2 s while someone asks); never waits
  // on the coordinator.
  WorkersView Workers();
  int domain_id() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hopsweep::serve
