#include <csignal>
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "coordinator/coordinator.h"
#include "idl/participant.h"

// hopsweep-coordinator: schedules sweeps for the workers on the DDS domain and records their
// results in one SQLite file. Runs until SIGTERM or SIGINT; restart it on the same --db and
// every running sweep resumes.
int main(int argc, char** argv) {
  hopsweep::coordinator::CoordinatorOptions options;
  CLI::App app("hopsweep-coordinator: schedules hopsweep sweeps and records their results");
  app.add_option("--db", options.db_path, "results database (SQLite file)");
  app.add_option("--domain", options.dds.domain_id, "DDS domain id (default $HOPSWEEP_DOMAIN or 0)");
  app.add_option("--dds-profile", options.dds.profile_file, "Fast DDS XML profile file");
  app.add_option("--identity", options.dds.identity,
                 "identity folder from hopsweep certs issue (default $HOPSWEEP_IDENTITY; none: unsecured)");
  app.add_option("--lease-ms", options.scheduler.lease_ms, "job lease before re-issue, ms");
  app.add_option("--max-failures", options.scheduler.max_failures, "failures before quarantine");
  app.add_option("--worker-timeout", options.scheduler.worker_timeout_s, "silent worker timeout, s");
  app.add_option("--max-points", options.scheduler.limits.max_points, "largest grid accepted");
  app.add_option("--commit-interval", options.commit_interval_s,
                 "seconds of results grouped into one database transaction")
      ->check(CLI::Range(0.0, 10.0));
  CLI11_PARSE(app, argc, argv);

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
