#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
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
  // The spec is validated before anything is opened or started: a rejected sweep writes nothing.
  const spec::SweepSpec sweep = spec::LoadSpecFile(c.spec_path, {c.max_points});
  if (c.workers < 1 || c.workers > 256) {
    throw model::ValidationError("workers", c.workers, "a whole number in [1, 256]");
  }
  // A verified job's second copy needs another worker, and a job whose copies differed a third:
  // with fewer the sweep would never end.
  if (sweep.verify_fraction > 0 && c.workers < 3) {
    throw model::ValidationError("workers", c.workers, "at least 3 for a spec with [verify] (a second copy by another worker, a third after a mismatch)");
  }
  if (c.threads_per_worker < 1 || c.threads_per_worker > 256) {
    throw model::ValidationError("threads", c.threads_per_worker, "a whole number in [1, 256]");
  }
  std::ifstream in(c.spec_path);
  std::stringstream text;
  text << in.rdbuf();

  coordinator::CoordinatorOptions options;
  options.db_path = c.db;
  // Never $HOPSWEEP_IDENTITY: that is the user's identity on a shared domain, not this run's.
  std::vector<std::string> worker_identities(c.workers, dds::kNoIdentity);
  std::string coordinator_identity = dds::kNoIdentity;
#if HOPSWEEP_WITH_SECURITY
  std::optional<certs::ThrowawayIdentities> identities;
  if (c.secure) {
    identities.emplace(c.workers);
    for (int i = 0; i < c.workers; ++i) worker_identities[i] = identities->worker(i);
    coordinator_identity = identities->coordinator();
  }
#else
  if (c.secure) throw CommandError("run --secure: this hopsweep is built without HOPSWEEP_WITH_SECURITY");
#endif
  options.dds = {c.dds.profile, c.dds.domain >= 0 ? c.dds.domain : PrivateDomain(), "hopsweep_participant",
                 coordinator_identity};
  options.scheduler.limits.max_points = c.max_points;
  options.scheduler.lease_ms = static_cast<std::uint32_t>(c.lease_s * 1000);
  const auto started = std::chrono::steady_clock::now();
  // The workers first: their processes load and create their participants while this one opens
  // the database and creates the coordinator's; a worker that starts before the coordinator
  // simply discovers it a moment later.
  LocalWorkers workers(FindProgram("hopsweep-worker"), c.workers, c.threads_per_worker, options.dds.domain_id, c.dds.profile, worker_identities);
  auto coordinator_owner = std::make_unique<coordinator::Coordinator>(options);
  coordinator::Coordinator& coordinator = *coordinator_owner;
  coordinator.Start();

  const coordinator::SubmitResult submitted = coordinator.Submit(text.str(), c.spec_path);
  if (!submitted.ok) throw CommandError(submitted.error);
  std::fprintf(stderr, "hopsweep run: sweep %s, %llu points in %llu jobs, %d worker(s), db %s\n",
               submitted.sweep_id.c_str(), static_cast<unsigned long long>(submitted.total),
               static_cast<unsigned long long>(submitted.jobs), c.workers, c.db.c_str());

  ProgressBar bar;
  protocol::Progress last;
  std::uint32_t alive = 0;
  for (;;) {
    const coordinator::CoordinatorStatus status = coordinator.Status();
    for (const auto& p : status.sweeps) {
      if (p.sweep_id == submitted.sweep_id) last = p;
    }
    alive = status.workers_alive;
    const bool finished = protocol::HasEnded(last.state);
    bar.Show({last.done, last.total, last.failed, last.samples_per_s, last.eta_s, alive}, finished);
    if (finished) break;
    if (workers.Alive() == 0) {
      throw CommandError("every worker process exited before the sweep finished (see their messages above)");
    }
    // A status is one hop through the coordinator's queue: polling often costs nothing and
    // ends the command within 20 ms of the sweep.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const coordinator::CoordinatorStatus final_status = coordinator.Status();
  if (last.done == last.total) {
    // Every point is stored, so nothing a worker still holds is needed (only a re-issued
    // copy can be): both sides shut down at once, each mostly Fast DDS tearing down.
    workers.SignalStop();
    coordinator_owner.reset();
    workers.Stop();
  } else {
    // Cancelled, or finished with quarantined jobs' points missing: late results are still
    // recorded, so the workers finish and deliver before the coordinator goes.
    workers.Stop();
    coordinator_owner.reset();
  }

  PrintSummary(c, sweep.name, submitted.sweep_id, last, final_status.counters, seconds, out);
  return last.done == last.total ? 0 : 3;
}

}  // namespace hopsweep::client
