#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <thread>

#include "client/cli/command_error.h"
#include "client/commands/stored_rows.h"
#include "client/commands/stored_sweep.h"
#include "client/commands/sweep_commands.h"
#include "client/output/progress_bar.h"
#include "client/output/result_printer.h"
#include "client/remote/control_client.h"
#include "core/protocol/control_bodies.h"
#include "core/spec/sweep_spec.h"

// The commands that talk to a coordinator over DDS, or read a results database directly.

namespace hopsweep::client {
namespace {

using nlohmann::ordered_json;
using protocol::ParseBody;

dds::DdsConfig ToConfig(const DdsOptions& o) { return {o.profile, o.domain, "hopsweep_participant", o.identity}; }

ControlClient Connect(const DdsOptions& o) {
  return ControlClient(ToConfig(o), std::chrono::milliseconds(static_cast<int>(o.timeout_s * 1000)));
}

ControlAnswer Ask(ControlClient& client, protocol::ControlCommand command, const std::string& id,
                  const std::string& argument = "") {
  ControlAnswer answer = client.Request(command, id, argument);
  if (!answer.ok) throw CommandError(answer.error);
  return answer;
}

}  // namespace

std::string ReadSpecText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Registered AddSubmit(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("spec", c->spec_path, "sweep spec (TOML)")->required();
  sub.add_option("--max-points", c->max_points, "reject grids above this many points");
  sub.add_flag("--json", c->json, "print the reply as JSON");
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunSubmit);
}

Registered AddWatch(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("id", c->sweep_id, "sweep id")->required();
  sub.footer("Exit code: 0 when the sweep ends (done, cancelled or held), 3 when it ends incomplete (quarantined "
             "jobs' points are missing: `hopsweep retry ID` runs them again), 2 on an error.");
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunWatch);
}

Registered AddStatus(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("id", c->sweep_id, "only this sweep");
  sub.add_flag("--json", c->json, "print JSON");
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunStatus);
}

Registered AddList(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("--db", c->db, "read this database directly (no coordinator)");
  sub.add_option("--format", c->format, "table | csv | json");
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunList);
}

Registered AddCancel(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("id", c->sweep_id, "sweep id")->required();
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunCancel);
}

Registered AddRetry(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("id", c->sweep_id, "sweep id")->required();
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunRetry);
}

Registered AddQuery(CLI::App& sub) {
  auto c = std::make_shared<SweepCommand>();
  sub.add_option("id", c->sweep_id, "sweep id")->required();
  sub.add_option("--where", c->where, "filter, e.g. \"model = 'full' and ehat < 6\"");
  sub.add_option("--format", c->format, "table | csv | json");
  sub.add_option("--db", c->db, "read this database directly (no coordinator)");
  AddDdsOptions(sub, c->dds);
  return Bind(c, RunQuery);
}

int RunSubmit(const SweepCommand& c, std::ostream& out) {
  // Validate here first: a bad spec is reported without any coordinator, and never sent.
  spec::LoadSpecFile(c.spec_path, {c.max_points});
  ControlClient client = Connect(c.dds);
  const ControlAnswer answer = Ask(client, protocol::ControlCommand::kSubmit, c.spec_path, ReadSpecText(c.spec_path));
  const auto reply = ParseBody<protocol::SubmitReply>(answer.bodies.at(0));
  if (c.json) out << protocol::Json(reply).dump() << "\n";
  else out << reply.sweep_id << "\n";
  return 0;
}

int RunStatus(const SweepCommand& c, std::ostream& out) {
  ControlClient client = Connect(c.dds);
  const ControlAnswer answer = Ask(client, protocol::ControlCommand::kStatus, c.sweep_id);
  const auto status = ParseBody<protocol::StatusReply>(answer.bodies.at(0));
  if (c.json) {
    out << protocol::Json(status).dump() << "\n";
    return 0;
  }
  out << "workers alive: " << status.workers_alive << "\n";
  const std::vector<std::string> columns = {"id", "name", "state", "total", "done", "failed", "duplicates",
                                            "recomputed_samples", "quarantined_jobs", "samples_per_s", "owner"};
  RowPrinter printer(RowFormat::kTable, columns, out);
  for (const protocol::Progress& p : status.sweeps) {
    const ordered_json s = p;
    ordered_json row = ordered_json::array();
    for (const std::string& col : columns) row.push_back(s.at(col));
    printer.Row(row);
  }
  printer.Finish();
  // The cost of faults: results refused or dropped, by cause (counted since the coordinator
  // started), and the samples computed more than once.
  out << "ignored messages: " << protocol::Json(status.ignored_messages).dump() << "\n";
  out << "samples computed more than once: " << status.duplicates << " duplicates, " << status.refused_samples
      << " in refused batches\n";
  // [verify]: shown once any job was checked (docs/sweep-spec.md).
  if (status.verify_samples > 0) {
    out << "verification: " << status.verified_jobs << " job(s) matched, " << status.verify_mismatches
        << " differed (discarded, computed by a third worker), " << status.verify_samples << " samples of second copies\n";
  }
  return 0;
}

int RunList(const SweepCommand& c, std::ostream& out) {
  std::vector<protocol::SweepSummary> list;
  if (!c.db.empty()) {
    list = StoredSweeps(c.db);
  } else {
    ControlClient client = Connect(c.dds);
    list = ParseBody<std::vector<protocol::SweepSummary>>(Ask(client, protocol::ControlCommand::kList, "").bodies.at(0));
  }
  PrintSweeps(list, FormatFlag(c.format), out);
  return 0;
}

int RunCancel(const SweepCommand& c, std::ostream& out) {
  ControlClient client = Connect(c.dds);
  Ask(client, protocol::ControlCommand::kCancel, c.sweep_id);
  out << "cancelled " << c.sweep_id << "\n";
  return 0;
}

int RunRetry(const SweepCommand& c, std::ostream& out) {
  ControlClient client = Connect(c.dds);
  const auto reply = ParseBody<protocol::RetryReply>(Ask(client, protocol::ControlCommand::kRetry, c.sweep_id).bodies.at(0));
  out << "retrying " << reply.retried_jobs << " quarantined job(s) of " << c.sweep_id << "\n";
  return 0;
}

int RunQuery(const SweepCommand& c, std::ostream& out) {
  const RowFormat format = FormatFlag(c.format);
  if (!c.db.empty()) {
    PrintStoredSamples(c.db, c.sweep_id, c.where, format, out);
    return 0;
  }
  ControlClient client = Connect(c.dds);
  const ControlAnswer answer = Ask(client, protocol::ControlCommand::kQuery, c.sweep_id, c.where);
  RowPrinter printer(format, ParseBody<protocol::QueryHeader>(answer.bodies.at(0)).columns, out);
  for (std::size_t i = 1; i < answer.bodies.size(); ++i) {
    const ordered_json chunk = ordered_json::parse(answer.bodies[i]);  // outlives the loop
    for (const auto& row : chunk["rows"]) printer.Row(row);
  }
  printer.Finish();
  return 0;
}

int RunWatch(const SweepCommand& c, std::ostream& out) {
  ControlClient client = Connect(c.dds);
  // Fails with "unknown sweep id" before any waiting.
  const auto status =
      ParseBody<protocol::StatusReply>(Ask(client, protocol::ControlCommand::kStatus, c.sweep_id).bodies.at(0));
  ProgressBar bar;
  protocol::SweepState state = protocol::SweepState::kRunning;
  ProgressLine line;
  for (const protocol::Progress& p : status.sweeps) {
    state = p.state;
    line = {p.done, p.total, p.failed, p.samples_per_s, p.eta_s, status.workers_alive};
  }
  if (status.sweeps.empty()) {
    // Not in the coordinator's memory: finished before it started, or cancelled.
    const auto list =
        ParseBody<std::vector<protocol::SweepSummary>>(Ask(client, protocol::ControlCommand::kList, "").bodies.at(0));
    for (const protocol::SweepSummary& s : list) {
      if (s.id != c.sweep_id) continue;
      state = s.state;
      line = {s.done, s.total, s.failed, 0, -1, status.workers_alive};
    }
  }
  auto last_update = std::chrono::steady_clock::now();
  while (state == protocol::SweepState::kRunning) {
    if (auto p = client.LatestProgress(c.sweep_id)) {
      state = p->state;
      line = {p->done, p->total, p->failed, p->samples_per_s, p->eta_s, p->workers_alive};
      last_update = std::chrono::steady_clock::now();
      bar.Show(line, protocol::HasEnded(state));
    } else if (std::chrono::steady_clock::now() - last_update > std::chrono::duration<double>(c.dds.timeout_s)) {
      throw CommandError("no progress from the coordinator for " +
                               std::to_string(static_cast<int>(c.dds.timeout_s)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  bar.Show(line, true);
  out << c.sweep_id << " " << protocol::Name(state) << ": " << line.done << "/" << line.total << " points, "
      << line.failed << " failed\n";
  return state == protocol::SweepState::kIncomplete ? kExitIncomplete : 0;
}

}  // namespace hopsweep::client
