// A coordinator built without some of the real coordinator's checks, for the counterparts that
// show what each check stops. Never installed; hopsweep-coordinator has no switch for any.
//   hopsweep_unchecked_coordinator DB IDENTITY [roles|replies]    (domain and profile from the
//   environment, as hopsweep-coordinator's defaults; runs until SIGTERM)
//     roles (the default): the receiver does not check its senders' roles (nor that a worker's id
//            is its certificate's), and the scheduler believes a worker's announced threads and
//            gives it full credits before it has stored anything (secure_roles_test.sh,
//            secure_insiders_test.sh)
//     replies: replies cached and submits de-duplicated by the ids the sender chose alone, not
//            per sender (secure_replies_test.sh: another identity answers a client's request)
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>

#include "coordinator/coordinator.h"
#include "idl/participant.h"

int main(int argc, char** argv) {
  const std::string check = argc == 4 ? argv[3] : "roles";
  if ((argc != 3 && argc != 4) || (check != "roles" && check != "replies")) {
    std::fprintf(stderr, "usage: %s DB IDENTITY [roles|replies]\n", argv[0]);
    return 2;
  }
  hopsweep::coordinator::CoordinatorOptions options;
  options.db_path = argv[1];
  options.dds.identity = argv[2];
  options.check_sender_roles = check != "roles";
  options.replies_per_sender = check != "replies";
  if (check == "roles") {
    options.scheduler.max_threads = UINT32_MAX - 1;
    options.scheduler.unproven_jobs = UINT32_MAX;
  }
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
