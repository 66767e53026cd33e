#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/protocol/messages.h"

// The bodies of the coordinator's control replies (ControlReply::body is their JSON text), typed:
// the coordinator fills these structs and encodes them, the CLI and the dashboard decode them,
// through the one to_json/from_json pair of each below, both made from one field table per struct
// (control_bodies.cc), so a renamed field breaks its readers at compile time. Keys come out in the
// table's order, which is what `hopsweep status --json` and the dashboard print. from_json throws
// nlohmann::json::exception on a missing key or a wrong type; a field derived from others
// (recomputed_samples) is written, never read.

namespace hopsweep::protocol {

using Json = nlohmann::ordered_json;

// submit: the new sweep (its keys in alphabetical order, as the coordinator has always sent them).
struct SubmitReply {
  std::string sweep_id;
  std::uint64_t total = 0;  // points
  std::uint64_t jobs = 0;

  bool operator==(const SubmitReply&) const = default;
};

// retry: how many quarantined jobs run again.
struct RetryReply {
  std::string sweep_id;
  std::uint32_t retried_jobs = 0;

  bool operator==(const RetryReply&) const = default;
};

// record-design: the design's id in the coordinator's database (`hopsweep design ID --db FILE`).
struct DesignReply {
  std::string design_id;

  bool operator==(const DesignReply&) const = default;
};

// status: results refused or dropped since the coordinator started, by cause.
struct IgnoredMessages {
  std::uint64_t wrong_version = 0, malformed = 0, stale = 0, not_holder = 0, wrong_model = 0;

  bool operator==(const IgnoredMessages&) const = default;
};

// status: messages refused for their sender's role (secured domains only, else all 0).
struct RefusedMessages {
  std::uint64_t work_requests = 0, results = 0, controls = 0, foreign_worker_ids = 0;

  bool operator==(const RefusedMessages&) const = default;
};

// status: one worker as the coordinator knows it (its WorkerInfo, then how it does).
struct WorkerRow {
  std::string id;
  std::string host;
  std::uint32_t threads = 1;
  std::string build_version;
  double samples_per_s = 0;     // points it stored over the last few seconds
  double last_seen_s = 0;       // seconds since its last message
  std::uint32_t held_jobs = 0;  // queued or running

  bool operator==(const WorkerRow&) const = default;
};

// status [ID]: the sweeps in the coordinator's memory (their Progress; each sweep's
// workers_alive is not sent, the reply's own is), its workers and its counters.
struct StatusReply {
  std::uint32_t workers_alive = 0;
  std::vector<Progress> sweeps;
  IgnoredMessages ignored_messages;
  std::uint64_t duplicates = 0;
  std::uint64_t rewritten_samples = 0;  // of batches written again and stored already: sent twice, computed once
  std::uint64_t refused_samples = 0;
  std::uint64_t reissued_jobs = 0;
  std::uint64_t reused_points = 0;
  std::uint64_t resent_assignments = 0;
  std::uint64_t released_jobs = 0;
  std::uint64_t adopted_jobs = 0;
  std::uint64_t earlier_holder_batches = 0;  // results taken from a holder of an earlier attempt
  std::uint64_t dropped_jobs = 0;            // holders told to drop a job another's results completed
  std::uint64_t crash_reports = 0;           // crashes restarted workers reported against a job
  std::uint64_t verified_jobs = 0;           // [verify]: second copies that matched
  std::uint64_t verify_mismatches = 0;       // ... that differed (discarded, computed by a third worker)
  std::uint64_t verify_samples = 0;          // samples of second copies
  RefusedMessages refused_messages;
  std::uint64_t unauthenticated_participants = 0;
  std::vector<WorkerRow> workers;

  bool operator==(const StatusReply&) const = default;
};

// list: one stored sweep with its counts (an array of these is the reply). The coordinator reads
// it from its database (store::SweepToJson gives the same JSON; the client's tests compare them).
struct SweepSummary {
  std::string id;
  std::string name;
  SweepState state = SweepState::kRunning;
  std::uint64_t total = 0;
  std::uint64_t done = 0;             // points with a stored result
  std::uint64_t failed = 0;           // of those, without a gait
  std::uint64_t duplicates = 0;
  std::uint64_t refused_samples = 0;  // with duplicates, recomputed_samples (derived)
  double created_at = 0;              // unix time, s
  double finished_at = 0;             // 0 while running
  std::string message;
  std::string owner;                  // certificate subject; empty on an unsecured domain

  bool operator==(const SweepSummary&) const = default;
};

// query: the first chunk names the columns; every later chunk carries rows of cells.
struct QueryHeader {
  std::vector<std::string> columns;

  bool operator==(const QueryHeader&) const = default;
};

// A sweep's state by its name; a name this build does not know reads as kDone (ended, for this
// build: a newer coordinator's state).
void to_json(Json& j, SweepState state);
void from_json(const Json& j, SweepState& state);

void to_json(Json& j, const SubmitReply& r);
void from_json(const Json& j, SubmitReply& r);
void to_json(Json& j, const RetryReply& r);
void from_json(const Json& j, RetryReply& r);
void to_json(Json& j, const DesignReply& r);
void from_json(const Json& j, DesignReply& r);
void to_json(Json& j, const IgnoredMessages& m);
void from_json(const Json& j, IgnoredMessages& m);
void to_json(Json& j, const RefusedMessages& m);
void from_json(const Json& j, RefusedMessages& m);
void to_json(Json& j, const WorkerRow& w);
void from_json(const Json& j, WorkerRow& w);
// A sweep's progress as status lists it: id for sweep_id, its state by name, no workers_alive.
void to_json(Json& j, const Progress& p);
void from_json(const Json& j, Progress& p);
void to_json(Json& j, const StatusReply& r);
void from_json(const Json& j, StatusReply& r);
void to_json(Json& j, const SweepSummary& s);
void from_json(const Json& j, SweepSummary& s);
void to_json(Json& j, const QueryHeader& h);
void from_json(const Json& j, QueryHeader& h);

// A reply body's text as its struct (throws nlohmann::json::exception when it is not one).
template <class Body>
Body ParseBody(const std::string& text) {
  return Json::parse(text).get<Body>();
}

}  // namespace hopsweep::protocol
