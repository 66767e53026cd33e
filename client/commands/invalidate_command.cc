#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>

#include "client/cli/command_list.h"
#include "client/commands/stored_sweep.h"
#include "core/model/validation_error.h"
#include "core/store/results_store.h"

// hopsweep invalidate --worker ID --db DB [--reason TEXT]: no later sweep reuses what this worker
// computed (a worker found lying, by [verify] or otherwise). Its points stay with the sweeps that
// stored them, where provenance names it (`--where "worker_id = '...'"` finds them); only reuse
// stops. It writes the database, so it takes the coordinator's own lock: it runs while no
// coordinator has the file open (docs/security.md, "Workers that lie"), and never races the
// coordinator's reuse lookups.

namespace hopsweep::client {
namespace {

struct InvalidateCommand {
  std::string worker;
  std::string db;
  std::string reason = "hopsweep invalidate";
};

int RunInvalidate(const InvalidateCommand& c, std::ostream& out) {
  if (c.worker.empty()) throw model::ValidationError("worker", "(empty)", "a worker id (on a secured domain, its certificate's worker name)");
  RequireDatabase(c.db, "invalidate");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kWrite);
  const store::ResultsStore::DistrustOutcome outcome = store.DistrustWorker(c.worker, c.reason);
  out << "worker " << c.worker << ": " << outcome.points << " stored point(s) "
      << (outcome.already ? "were already" : "are now") << " excluded from reuse by later sweeps\n";
  return 0;
}

}  // namespace

Registered AddInvalidate(CLI::App& sub) {
  auto c = std::make_shared<InvalidateCommand>();
  sub.add_option("--worker", c->worker, "the worker id whose results no later sweep may reuse")->required();
  sub.add_option("--db", c->db, "the results database (no coordinator may have it open)")->required();
  sub.add_option("--reason", c->reason, "why, kept in the database");
  return Bind(c, RunInvalidate);
}

}  // namespace hopsweep::client
