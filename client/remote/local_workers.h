#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

// The worker processes `hopsweep run` starts in the background: spawned from the
// hopsweep-worker program (its path found by the caller: client/cli/programs.h), stopped by PID (SIGTERM, then SIGKILL after a
// grace period), and never left behind.

namespace hopsweep::client {

class LocalWorkers {
 public:
  // `program` is hopsweep-worker's path; `identities[i]` is worker i's --identity (a folder, or
  // "none" for an unsecured run).
  LocalWorkers(const std::string& program, int count, int threads_each, int domain_id, const std::string& dds_profile,
               const std::vector<std::string>& identities);
  ~LocalWorkers();  // Stop()
  LocalWorkers(const LocalWorkers&) = delete;
  LocalWorkers& operator=(const LocalWorkers&) = delete;

  // Processes still running.
  int Alive();
  // SIGTERM to every worker, without waiting.
  void SignalStop();
  // SIGTERM, then waits for them to exit (SIGKILL after a grace period).
  void Stop();

 private:
  std::vector<pid_t> pids_;
};

}  // namespace hopsweep::client
