#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <memory>
#include <ostream>
#include <thread>
#include <unistd.h>

#include "client/cli/command_error.h"
#include "client/cli/command_list.h"
#include "client/cli/dds_options.h"
#include "client/design/design_json.h"
#include "client/design/design_search.h"
#include "client/design/local_evaluator.h"
#include "client/commands/stored_sweep.h"
#include "core/design/design_spec.h"
#include "core/store/results_store.h"
#if HOPSWEEP_WITH_DDS
#include "client/cli/programs.h"
#include "client/commands/sweep_commands.h"
#include "client/design/fleet_evaluator.h"
#include "client/remote/control_client.h"
#include "client/remote/local_workers.h"
#include "core/design/evaluation_spec.h"
#include "core/protocol/control_bodies.h"
#include "coordinator/coordinator.h"
#endif

// hopsweep design SPEC | ID: optimise a robot's design ([design], docs/design.md) and print the
// best design, or say plainly that no evaluated design is feasible (exit 3).
//   design SPEC               evaluations in this process
//   design SPEC --db FILE     on local workers through an embedded coordinator, every evaluation
//                             an adaptive sweep stored in FILE (reused, resumable; = run SPEC)
//   design ID --db FILE       the stored design, replayed from its stored evaluations

namespace hopsweep::client {
namespace {

struct DesignCommand {
  std::string target;  // a design spec file, or a design's id with --db
  std::string db;
  int threads = 0;     // in-process: 0 is one per core; fleet: per worker (default 1)
  int workers = 2;
  double lease_s = 30.0;
  bool json = false;
  bool remote = false; // on the domain's long-running coordinator, whose database --db names
  DdsOptions dds;
};

// Exit code of a search in which no evaluated design is feasible: it ran, but has no answer.
constexpr int kNoFeasibleDesign = 3;

int Print(const design::DesignSpec& spec, const design::DesignRun& run, bool json, std::ostream& out) {
  out << (json ? design::DesignRunToJson(spec, run).dump() + "\n" : design::DesignRunToText(spec, run));
  return run.best ? 0 : kNoFeasibleDesign;
}

// The stored design `id`, its search replayed from its stored evaluations.
int RunStored(const DesignCommand& c, std::ostream& out) {
  if (!std::filesystem::exists(c.db)) throw CommandError("--db " + c.db + ": no such database");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  const design::StoredDesign stored = LoadDesign(store, c.target);
  out << (c.json ? "" : "design id " + stored.row.id + "\n");
  return Print(stored.spec, stored.run, c.json, out);
}

}  // namespace

#if HOPSWEEP_WITH_DDS
// A domain of its own per run, so two runs on one machine never see each other's jobs.
int DesignDomain(const DdsOptions& dds) { return dds.domain >= 0 ? dds.domain : 100 + static_cast<int>(getpid() % 100); }

int RunDesignOnFleet(const RunCommand& c, std::ostream& out) {
  // Validated before anything is opened or started: a rejected design writes nothing.
  const design::DesignSpec spec = design::LoadDesignFile(c.spec_path);
  if (c.secure) throw CommandError("design --secure: not supported; run the design on an unsecured private domain");
  const std::string id = design::DesignId(spec.base.text);
  {
    store::ResultsStore writer(c.db, store::ResultsStore::Access::kWrite);
    writer.RecordDesign({id, spec.base.name, spec.base.text, 0});
  }
  coordinator::CoordinatorOptions options;
  options.db_path = c.db;
  options.dds = {c.dds.profile, DesignDomain(c.dds), "hopsweep_participant", dds::kNoIdentity};
  options.scheduler.lease_ms = static_cast<std::uint32_t>(c.lease_s * 1000);
  LocalWorkers workers(FindProgram("hopsweep-worker"), c.workers, c.threads_per_worker, options.dds.domain_id,
                       c.dds.profile, std::vector<std::string>(c.workers, dds::kNoIdentity));
  auto embedded = std::make_unique<coordinator::Coordinator>(options);
  embedded->Start();
  std::fprintf(stderr, "hopsweep design: %s, %d worker(s), db %s\n", id.c_str(), c.workers, c.db.c_str());
  design::FleetEvaluator fleet(spec, c.db, {
      [&](const std::string& text) {
        const coordinator::SubmitResult r = embedded->Submit(text, c.spec_path);
        if (!r.ok) throw CommandError(r.error);
        return r.sweep_id;
      },
      [&] {
        if (workers.Alive() == 0) throw CommandError("every worker process exited before the design finished");
      }});
  const design::DesignRun run = design::SearchDesign(spec, std::ref(fleet));
  workers.SignalStop();  // every evaluation is stored: nothing a worker still holds is needed
  embedded.reset();
  workers.Stop();
  std::fprintf(stderr, "hopsweep design: %llu evaluation sweep(s) computed, %llu reused, %llu resumed\n",
               static_cast<unsigned long long>(fleet.counts().submitted),
               static_cast<unsigned long long>(fleet.counts().reused),
               static_cast<unsigned long long>(fleet.counts().resumed));
  out << (c.json ? "" : "design id " + id + " (hopsweep design " + id + " --db " + c.db + ")\n");
  return Print(spec, run, c.json, out);
}

// A coordinator's refusal of a request (as against no coordinator answering).
struct Refused : CommandError {
  using CommandError::CommandError;
};

// Control requests to the domain's coordinator. When none answers in time (it may be
// restarting), a request is asked again of whichever coordinator answers next, up to kAttempts,
// unless `carried_out` (asked before each retry) finds that it was carried out and only its reply
// was lost: then there is no answer. Throws Refused when a coordinator refuses it, CommandError
// when none answers.
class RemoteControl {
 public:
  explicit RemoteControl(const DdsOptions& dds) : dds_(dds) {}

  std::optional<ControlAnswer> Ask(protocol::ControlCommand command, const std::string& name, const std::string& text,
                                   const std::function<bool()>& carried_out) {
    for (int attempt = 0;; ++attempt) {
      try {
        if (!client_) {
          client_ = std::make_unique<ControlClient>(dds::DdsConfig{dds_.profile, dds_.domain, "hopsweep_participant", dds_.identity},
                                                    std::chrono::milliseconds(static_cast<int>(dds_.timeout_s * 1000)));
        }
        ControlAnswer answer = client_->Request(command, name, text);
        if (!answer.ok) throw Refused(answer.error);
        return answer;
      } catch (const CommandError&) {
        throw;  // the coordinator refused it
      } catch (const std::runtime_error& e) {  // no coordinator answered in time
        if (attempt >= kAttempts) throw CommandError(std::string("design --remote: ") + e.what());
        client_.reset();  // bound to a coordinator that no longer answers
        if (carried_out()) return std::nullopt;
      }
    }
  }

 private:
  static constexpr int kAttempts = 5;  // of --timeout each: a restart takes a second or two
  DdsOptions dds_;
  std::unique_ptr<ControlClient> client_;
};

// An evaluation sweep submitted to the domain's coordinator: its id, read from the database when
// the reply was what was lost.
class RemoteSubmitter {
 public:
  RemoteSubmitter(RemoteControl& control, std::string db) : control_(control), db_(std::move(db)) {}

  std::string operator()(const std::string& text) {
    std::string stored_id;
    const auto stored = [&] {
      store::ResultsStore store(db_, store::ResultsStore::Access::kRead);
      if (auto row = store.SweepWithSpec(text)) stored_id = row->id;
      return !stored_id.empty();
    };
    const std::optional<ControlAnswer> answer = control_.Ask(protocol::ControlCommand::kSubmit, "design evaluation", text, stored);
    return answer ? protocol::ParseBody<protocol::SubmitReply>(answer->bodies.at(0)).sweep_id : stored_id;
  }

 private:
  RemoteControl& control_;
  std::string db_;
};

// The design recorded in the coordinator's database (which this process may only read), so that
// `design ID --db FILE` and the dashboard know it. Its id either way. A coordinator that refuses
// to record it (one older than record-design) is said on stderr, and the design runs unrecorded;
// none answering ends the command, as it would at the first submit.
std::string RecordRemoteDesign(RemoteControl& control, const design::DesignSpec& spec, const DesignCommand& c) {
  const std::string id = design::DesignId(spec.base.text);
  const auto recorded = [&] {
    store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
    return store.Design(id).has_value();
  };
  try {
    control.Ask(protocol::ControlCommand::kRecordDesign, c.target, spec.base.text, recorded);
  } catch (const Refused& e) {
    std::fprintf(stderr, "hopsweep design: %s is not recorded in the coordinator's database (%s): `design %s --db %s` will not know it\n",
                 id.c_str(), e.what(), id.c_str(), c.db.c_str());
  }
  return id;
}

int RunDesignRemote(const DesignCommand& c, std::ostream& out) {
  const design::DesignSpec spec = design::LoadDesignFile(c.target);
  if (!std::filesystem::exists(c.db)) {
    throw CommandError("--db " + c.db + ": no such database (with --remote, the coordinator's, read directly)");
  }
  RemoteControl control(c.dds);
  const std::string id = RecordRemoteDesign(control, spec, c);
  RemoteSubmitter submitter(control, c.db);
  design::FleetEvaluator fleet(spec, c.db, {std::ref(submitter), {}});
  const design::DesignRun run = design::SearchDesign(spec, std::ref(fleet));
  std::fprintf(stderr, "hopsweep design: %llu evaluation sweep(s) computed, %llu reused, %llu resumed\n",
               static_cast<unsigned long long>(fleet.counts().submitted),
               static_cast<unsigned long long>(fleet.counts().reused),
               static_cast<unsigned long long>(fleet.counts().resumed));
  out << (c.json ? "" : "design id " + id + " (hopsweep design " + id + " --db " + c.db + ")\n");
  return Print(spec, run, c.json, out);
}
#endif

namespace {

int RunDesign(const DesignCommand& c, std::ostream& out) {
  std::error_code ec;
  const bool is_file = std::filesystem::is_regular_file(c.target, ec);
  if (!is_file) {
    if (c.db.empty()) throw CommandError("design " + c.target + ": no such spec file (a design's id needs --db FILE)");
    return RunStored(c, out);
  }
  if (!c.db.empty()) {
#if HOPSWEEP_WITH_DDS
    if (c.remote) return RunDesignRemote(c, out);
    RunCommand run;
    run.spec_path = c.target;
    run.db = c.db;
    run.workers = c.workers;
    run.threads_per_worker = c.threads > 0 ? c.threads : 1;
    run.lease_s = c.lease_s;
    run.dds = c.dds;
    run.json = c.json;
    return RunDesignOnFleet(run, out);
#else
    throw CommandError("design SPEC --db: this hopsweep is built without HOPSWEEP_WITH_DDS");
#endif
  }
  const design::DesignSpec spec = design::LoadDesignFile(c.target);
  const int threads = c.threads > 0 ? c.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const design::DesignRun run = design::SearchDesign(spec, [&](const std::vector<std::vector<double>>& designs) {
    return design::EvaluateHere(spec, designs, threads);
  });
  return Print(spec, run, c.json, out);
}

}  // namespace

Registered AddDesign(CLI::App& sub) {
  auto c = std::make_shared<DesignCommand>();
  sub.add_option("target", c->target, "design spec (TOML with a [design] table), or a stored design's id with --db")
      ->required();
  sub.add_option("--db", c->db, "results database: run the design on local workers into it, or read a stored design");
  sub.add_option("--workers", c->workers, "with SPEC --db: worker processes (default 2)")->check(CLI::Range(1, 256));
  sub.add_option("--threads", c->threads, "evaluation threads here (default: one per core); with --db: per worker")
      ->check(CLI::Range(0, 256));
  sub.add_option("--lease", c->lease_s, "with SPEC --db: job lease before re-issue, s (default 30)");
  sub.add_flag("--json", c->json, "print one JSON object");
#if HOPSWEEP_WITH_DDS
  sub.add_flag("--remote", c->remote,
               "with SPEC --db: on the domain's running coordinator (hopsweep-coordinator --db FILE on this machine)");
  AddDdsOptions(sub, c->dds);
#endif
  return Bind(c, RunDesign);
}

}  // namespace hopsweep::client
