#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>
#include <unistd.h>

#if HOPSWEEP_WITH_SECURITY
#include "client/certs/throwaway.h"
#endif
#include "client/cli/command_error.h"
#include "client/cli/programs.h"
#include "client/commands/sweep_commands.h"
#include "client/output/progress_bar.h"
#include "client/remote/local_workers.h"
#include "coordinator/coordinator.h"
#include "core/design/design_spec.h"
#include "core/spec/job_plan.h"
#include "core/spec/sweep_spec.h"
#include "core/model/validation_error.h"
#include "idl/participant.h"

// hopsweep run SPEC: the one-command local sweep. An embedded coordinator (in this process,
// on its own DDS participant) and N hopsweep-worker processes on a private DDS domain; live
// progress; a summary; nothing left running afterwards.

namespace hopsweep::client {
namespace {

// A domain of its own per run, so two runs on one machine never see each other's jobs.
int PrivateDomain() { return 100 + static_cast<int>(getpid() % 100); }

void CheckProcessCounts(const RunCommand& c, const spec::SweepSpec& sweep) {
  if (c.workers < 1 || c.workers > 256) {
    throw model::ValidationError("workers", c.workers, "a whole number in [1, 256]");
  }
  // A verified job's second copy needs another worker, and a job whose copies differed a third:
  // with fewer the sweep would never end.
  if (sweep.verify_fraction > 0 && c.workers < 3) {
    throw model::ValidationError("workers", c.workers,
                                 "at least 3 for a spec with [verify] (a second copy by another worker, a third after a mismatch)");
  }
  if (c.threads_per_worker < 1 || c.threads_per_worker > 256) {
    throw model::ValidationError("threads", c.threads_per_worker, "a whole number in [1, 256]");
  }
}

// This run's DDS identities: none, or with --secure throwaway ones made for it (deleted with
// this). Never $HOPSWEEP_IDENTITY: that is the user's identity on a shared domain, not this run's.
class RunIdentities {
 public:
  explicit RunIdentities(const RunCommand& c) : workers(c.workers, dds::kNoIdentity) {
#if HOPSWEEP_WITH_SECURITY
    if (!c.secure) return;
    made_.emplace(c.workers);
    for (int i = 0; i < c.workers; ++i) workers[i] = made_->worker(i);
    coordinator = made_->coordinator();
#else
    if (c.secure) throw CommandError("run --secure: this hopsweep is built without HOPSWEEP_WITH_SECURITY");
#endif
  }

  std::string coordinator = dds::kNoIdentity;
  std::vector<std::string> workers;

 private:
#if HOPSWEEP_WITH_SECURITY
  std::optional<certs::ThrowawayIdentities> made_;
#endif
};

coordinator::CoordinatorOptions RunOptions(const RunCommand& c, const RunIdentities& identities) {
  coordinator::CoordinatorOptions options;
  options.db_path = c.db;
  options.dds = {c.dds.profile, c.dds.domain >= 0 ? c.dds.domain : PrivateDomain(), "hopsweep_participant",
                 identities.coordinator};
  options.scheduler.limits.max_points = c.max_points;
  options.scheduler.lease_ms = static_cast<std::uint32_t>(c.lease_s * 1000);
  return options;
}

// Shows the sweep's progress until it ends; its last progress. Throws when every worker exited.
protocol::Progress FollowUntilEnded(coordinator::Coordinator& embedded, LocalWorkers& workers,
                                    const std::string& sweep_id) {
  ProgressBar bar;
  protocol::Progress last;
  for (;;) {
    const coordinator::CoordinatorStatus status = embedded.Status();
    for (const auto& p : status.sweeps) {
      if (p.sweep_id == sweep_id) last = p;
    }
    const bool finished = protocol::HasEnded(last.state);
    bar.Show({last.done, last.total, last.failed, last.samples_per_s, last.eta_s, status.workers_alive}, finished);
    if (finished) return last;
    if (workers.Alive() == 0) {
      throw CommandError("every worker process exited before the sweep finished (see their messages above)");
    }
    // A status is one hop through the coordinator's queue: polling often costs nothing and
    // ends the command within 20 ms of the sweep.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ShutDown(bool every_point_stored, LocalWorkers& workers, std::unique_ptr<coordinator::Coordinator>& embedded) {
  if (every_point_stored) {
    // Every point is stored, so nothing a worker still holds is needed (only a re-issued
    // copy can be): both sides shut down at once, each mostly Fast DDS tearing down.
    workers.SignalStop();
    embedded.reset();
    workers.Stop();
  } else {
    // Cancelled, or finished with quarantined jobs' points missing: late results are still
    // recorded, so the workers finish and deliver before the coordinator goes.
    workers.Stop();
    embedded.reset();
  }
}

void PrintSummary(const RunCommand& c, const std::string& name, const std::string& sweep_id, const protocol::Progress& last,
                  const coordinator::SchedulerCounters& counters, double seconds, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "sweep      %s (%s)\nstate      %s%s%s\npoints     %llu of %llu stored, %llu failed "
                "(no gait, falls, integrator), %llu duplicates ignored, %llu reused\n"
                "time       %.2f s, %.0f samples/s with %d worker(s)\ndatabase   %s\n",
                sweep_id.c_str(), name.c_str(), std::string(protocol::Name(last.state)).c_str(),
                last.message.empty() ? "" : ": ", last.message.c_str(),
                static_cast<unsigned long long>(last.done), static_cast<unsigned long long>(last.total),
                static_cast<unsigned long long>(last.failed), static_cast<unsigned long long>(counters.duplicates),
                static_cast<unsigned long long>(counters.reused), seconds, static_cast<double>(last.done) / seconds,
                c.workers, c.db.c_str());
  out << line << "next       hopsweep query " << sweep_id << " --db " << c.db << "\n";
}

}  // namespace

Registered AddRun(CLI::App& sub) {
  auto c = std::make_shared<RunCommand>();
  sub.add_option("spec", c->spec_path, "sweep spec (TOML)")->required();
  sub.add_option("--workers", c->workers, "worker processes (default 2)");
  sub.add_option("--threads", c->threads_per_worker, "threads per worker (default 1)");
  sub.add_option("--db", c->db, "results database (default hopsweep.db)");
  sub.add_option("--max-points", c->max_points, "reject grids above this many points");
  sub.add_option("--lease", c->lease_s, "job lease before re-issue, s (default 30)");
  sub.add_flag("--secure", c->secure,
               "DDS-Security between this run's processes, with identities made for it and deleted after");
  AddDdsOptions(sub, c->dds, /*with_identity=*/false);
  return Bind(c, RunSweep);
}

int RunSweep(const RunCommand& c, std::ostream& out) {
  if (design::HasDesignTable(ReadSpecText(c.spec_path))) return RunDesignOnFleet(c, out);
  // The spec is validated before anything is opened or started: a rejected sweep writes nothing.
  const spec::SweepSpec sweep = spec::LoadSpecFile(c.spec_path, {c.max_points});
  CheckProcessCounts(c, sweep);
  const std::string spec_text = ReadSpecText(c.spec_path);
  const RunIdentities identities(c);
  const coordinator::CoordinatorOptions options = RunOptions(c, identities);
  const auto started = std::chrono::steady_clock::now();
  // The workers first: their processes load and create their participants while this one opens
  // the database and creates the coordinator's; a worker that starts before the coordinator
  // simply discovers it a moment later.
  LocalWorkers workers(FindProgram("hopsweep-worker"), c.workers, c.threads_per_worker, options.dds.domain_id,
                       c.dds.profile, identities.workers);
  auto embedded = std::make_unique<coordinator::Coordinator>(options);
  embedded->Start();

  const coordinator::SubmitResult submitted = embedded->Submit(spec_text, c.spec_path);
  if (!submitted.ok) throw CommandError(submitted.error);
  std::fprintf(stderr, "hopsweep run: sweep %s, %llu points in %llu jobs, %d worker(s), db %s\n",
               submitted.sweep_id.c_str(), static_cast<unsigned long long>(submitted.total),
               static_cast<unsigned long long>(submitted.jobs), c.workers, c.db.c_str());

  const protocol::Progress last = FollowUntilEnded(*embedded, workers, submitted.sweep_id);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const coordinator::CoordinatorStatus final_status = embedded->Status();
  ShutDown(last.done == last.total, workers, embedded);
  PrintSummary(c, sweep.name, submitted.sweep_id, last, final_status.counters, seconds, out);
  return last.done == last.total ? 0 : 3;
}

}  // namespace hopsweep::client
