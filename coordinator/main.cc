#include <csignal>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "coordinator/coordinator.h"
#include "core/spec/sweep_spec.h"
#include "idl/participant.h"

// hopsweep-coordinator: schedules sweeps for the workers on the DDS domain and records their
// results in one SQLite file. Runs until SIGTERM or SIGINT; restart it on the same --db and
// every running sweep resumes.
int main(int argc, char** argv) {
  hopsweep::coordinator::CoordinatorOptions options;
  CLI::App app("hopsweep-coordinator: schedules hopsweep sweeps and records their results");
  app.add_option("--db", options.db_path, "results database (SQLite file)")
      ->check([](const std::string& v) { return v.empty() ? std::string("an empty --db would be a temporary database") : std::string(); });
  app.add_option("--domain", options.dds.domain_id, "DDS domain id (default $HOPSWEEP_DOMAIN or 0)");
  app.add_option("--dds-profile", options.dds.profile_file, "Fast DDS XML profile file");
  app.add_option("--identity", options.dds.identity,
                 "identity folder from hopsweep certs issue (default $HOPSWEEP_IDENTITY; none: unsecured)");
  // Every duration and count is range-checked: 0 or a huge value silently breaks scheduling.
  app.add_option("--lease-ms", options.scheduler.lease_ms, "job lease before re-issue, ms (renewed while a worker holds the job)")
      ->check(CLI::Range(100u, 86'400'000u));
  app.add_option("--max-failures", options.scheduler.max_failures, "failures before quarantine")->check(CLI::Range(1u, 1000u));
  app.add_option("--worker-timeout", options.scheduler.worker_timeout_s, "silent worker timeout, s")
      ->check(CLI::Range(0.5, 86'400.0));
  app.add_option("--max-points", options.scheduler.limits.max_points, "largest grid accepted")
      ->check(CLI::Range(std::uint64_t{1}, hopsweep::spec::kMaxPointsEver));
  app.add_option("--max-running-sweeps", options.quotas.max_running_sweeps,
                 "running sweeps one owner (certificate subject; unsecured: everyone) may have; 0: no limit")
      ->check(CLI::Range(0u, 1'000'000u));
  app.add_option("--max-queued-points", options.quotas.max_queued_points,
                 "points one owner's running sweeps may still have to compute; 0: no limit")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1'000'000'000'000}));
  app.add_option("--commit-interval", options.commit_interval_s,
                 "seconds of results grouped into one database transaction")
      ->check(CLI::Range(0.0, 10.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", "hopsweep-coordinator", e.what());  // bad input: exit 2, one line
    return 2;
  }

  // Signals are taken by sigwait on this thread, never by a handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    hopsweep::coordinator::Coordinator coordinator(options);
    coordinator.Start();
    std::fprintf(stderr, "hopsweep-coordinator: ready (db %s)\n", options.db_path.c_str());
    int signal = 0;
    sigwait(&signals, &signal);
    std::fprintf(stderr, "hopsweep-coordinator: stopping on signal %d\n", signal);
    coordinator.Stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopsweep-coordinator: %s\n", e.what());
    return hopsweep::dds::FinishProcess(1);
  }
  return hopsweep::dds::FinishProcess(0);
}
