// A coordinator whose receiver does not check its senders' roles: only for the counterpart in
// secure_roles_test.sh, which shows that an identity with allow-everything permissions then gets
// a submit through, the attack the real coordinator's check stops. Never installed.
//   hopsweep_unchecked_coordinator DB IDENTITY    (domain and profile from the environment, as
//   hopsweep-coordinator's defaults; runs until SIGTERM)
#include <csignal>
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
