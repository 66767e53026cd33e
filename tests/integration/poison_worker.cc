// A worker that crashes (abort) whenever it starts one chosen job of any sweep, as a job that
// crashes every worker would: only for fault_combo_test.sh's poison counterpart, never installed.
// Otherwise it is hopsweep-worker with one thread, its crash journal where hopsweep-worker would
// put it for the same id, so a restarted poison worker reports the crash like a real one.
//   hopsweep_poison_worker ID JOB    (domain and profile from the environment; until SIGTERM)
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "worker/worker_node.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s ID JOB\n", argv[0]);
    return 2;
  }
  hopsweep::worker::WorkerOptions options;
  options.worker_id = argv[1];
  options.test_crash_on_job = std::strtoull(argv[2], nullptr, 10);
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
    std::fprintf(stderr, "poison worker %s: ready, crashes on job %s\n", argv[1], argv[2]);
    node.Run();
    waiter.join();
  }
  return hopsweep::dds::FinishProcess(0);
}
