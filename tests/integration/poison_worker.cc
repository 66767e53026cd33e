// A worker that crashes (abort) whenever it starts one chosen job of any sweep, as a job that
// crashes every worker would: only for fault_combo_test.sh's poison counterpart, never installed.
// Otherwise it is hopsweep-worker with one thread, its crash journal where hopsweep-worker would
// put it for the same id, so a restarted poison worker reports the crash like a real one.
// With --lie instead of a job it crashes on nothing and lies: one output of each result batch
// is changed by a relative 1e-9 (WorkerOptions::test_lie), for verify_test.sh.
//   hopsweep_poison_worker ID JOB|--lie    (domain and profile from the environment; until SIGTERM)
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "worker/worker_node.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s ID JOB|--lie\n", argv[0]);
    return 2;
  }
  hopsweep::worker::WorkerOptions options;
  options.worker_id = argv[1];
  const std::string mode = argv[2];
  if (mode == "--lie") {
    options.test_lie = true;
  } else {
    options.test_crash_on_job = std::strtoull(argv[2], nullptr, 10);
  }
  const char* tmp = std::getenv("TMPDIR");
  options.crash_journal = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopsweep-worker-" + options.worker_id + ".crash";
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  {
    hopsweep::worker::WorkerNode node(options);
    std::thread waiter([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      node.Stop();
    });
    std::fprintf(stderr, "poison worker %s: ready, %s %s\n", argv[1], options.test_lie ? "lies" : "crashes on job",
                 options.test_lie ? "in every batch" : argv[2]);
    node.Run();
    waiter.join();
  }
  return hopsweep::dds::FinishProcess(0);
}
