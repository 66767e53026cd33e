#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "core/model/validation_error.h"
#include "worker/worker_node.h"

// hopsweep-worker: computes sweep jobs for the coordinator on the DDS domain until SIGTERM or
// SIGINT (or --exit-when-idle), then hands back its queued jobs, finishes its running ones and
// exits. The signal is taken by a thread of its own (sigwait), which tells the node to stop.
int main(int argc, char** argv) {
  hopsweep::worker::WorkerOptions options;
  options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App app("hopsweep-worker: computes hopsweep jobs");
  app.add_option("--threads", options.threads, "compute threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--id", options.worker_id, "worker id (default host-pid-random)");
  app.add_option("--domain", options.dds.domain_id, "DDS domain id (default $HOPSWEEP_DOMAIN or 0)");
  app.add_option("--dds-profile", options.dds.profile_file, "Fast DDS XML profile file");
  app.add_option("--identity", options.dds.identity,
                 "identity folder from hopsweep certs issue (default $HOPSWEEP_IDENTITY; none: unsecured)");
  std::optional<double> idle_exit_s;
  app.add_option("--exit-when-idle", idle_exit_s,
                 "exit after holding no job for SECONDS (> 0; counted once a coordinator matched)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", "hopsweep-worker", e.what());  // bad input: exit 2, one line
    return 2;
  }
  // A crash's record, read back by the next worker of the same id (crash_journal.h). A worker
  // without --id gets a new id each start, so nothing would read it.
  if (!options.worker_id.empty() && options.worker_id.find('/') == std::string::npos) {
    const char* tmp = std::getenv("TMPDIR");
    options.crash_journal = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopsweep-worker-" + options.worker_id + ".crash";
  }
  if (idle_exit_s) {
    if (!(*idle_exit_s > 0) || !std::isfinite(*idle_exit_s)) {
      std::fprintf(stderr, "hopsweep-worker: %s\n",
                   hopsweep::model::ValidationError("--exit-when-idle", *idle_exit_s,
                                                    "a finite number of seconds > 0").what());
      return 2;
    }
    options.exit_when_idle_s = *idle_exit_s;
  }

  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // inherited by every thread created below
  int code = 0;
  try {
    hopsweep::worker::WorkerNode node(options);
    std::atomic<bool> signalled{false};
    std::thread waiter([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      signalled = true;
      node.Stop();
    });
    struct ReleaseWaiter {  // however Run() ends, the waiter is gone before the node
      std::thread& thread;
      const std::atomic<bool>& signalled;
      ~ReleaseWaiter() {
        if (!signalled) pthread_kill(thread.native_handle(), SIGTERM);
        thread.join();
      }
    } release{waiter, signalled};
    std::fprintf(stderr, "hopsweep-worker %s: ready, %d threads\n", node.id().c_str(), options.threads);
    node.Run();
    if (signalled) {  // Slurm's scancel and time limit, systemd's stop: the drain is complete
      std::fprintf(stderr, "hopsweep-worker %s: stopped on a signal after finishing its jobs\n",
                   node.id().c_str());
    }
    std::fprintf(stderr,
                 "hopsweep-worker %s: stopped; %llu message(s) ignored, %llu refused (sender not a coordinator)\n",
                 node.id().c_str(), static_cast<unsigned long long>(node.ignored_messages()),
                 static_cast<unsigned long long>(node.refused_messages()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hopsweep-worker: %s\n", e.what());
    code = 1;
  }
  return hopsweep::dds::FinishProcess(code);
}
