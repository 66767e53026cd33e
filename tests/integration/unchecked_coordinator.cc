// A coordinator whose receiver does not check its senders' roles (nor that a worker's id is its
// certificate's), and whose scheduler believes a worker's announced threads and gives it its full
// credits before it has stored anything: only for the counterparts in secure_roles_test.sh and
// secure_insiders_test.sh, which show the attacks the real coordinator's checks stop. Never
// installed.
//   hopsweep_unchecked_coordinator DB IDENTITY    (domain and profile from the environment, as
//   hopsweep-coordinator's defaults; runs until SIGTERM)
#include <csignal>
#include <cstdint>
#include <cstdio>

#include "coordinator/coordinator.h"
#include "idl/participant.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DB IDENTITY\n", argv[0]);
    return 2;
  }
  hopsweep::coordinator::CoordinatorOptions options;
  options.db_path = argv[1];
  options.dds.identity = argv[2];
  options.check_sender_roles = false;
  options.scheduler.max_threads = UINT32_MAX - 1;
  options.scheduler.unproven_jobs = UINT32_MAX;
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  {
    hopsweep::coordinator::Coordinator coordinator(options);
    coordinator.Start();
    std::fprintf(stderr, "unchecked coordinator: ready (db %s)\n", options.db_path.c_str());
    int signal = 0;
    sigwait(&signals, &signal);
    coordinator.Stop();
  }
  return hopsweep::dds::FinishProcess(0);
}
