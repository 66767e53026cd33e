// A coordinator built without one of the real coordinator's checks, for the counterparts that
// show what each check stops. Never installed; hopsweep-coordinator has no switch for either.
//   hopsweep_unchecked_coordinator DB IDENTITY [roles|replies]    (domain and profile from the
//   environment, as hopsweep-coordinator's defaults; runs until SIGTERM)
//     roles (the default): the receiver does not check its senders' roles (secure_roles_test.sh:
//            an identity with allow-everything permissions gets a submit through)
//     replies: replies cached and submits de-duplicated by the ids the sender chose alone, not
//            per sender (secure_replies_test.sh: another identity answers a client's request)
#include <csignal>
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
