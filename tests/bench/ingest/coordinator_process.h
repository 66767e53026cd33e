#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

// The real hopsweep-coordinator as a child process of the benchmark: started with the given
// arguments, measured through /proc (CPU of all its threads, peak resident set), stopped by PID.

namespace hopsweep::bench {

class CoordinatorProcess {
 public:
  CoordinatorProcess(const std::string& program, const std::vector<std::string>& args, const std::string& log);
  ~CoordinatorProcess();  // SIGKILL if still running
  CoordinatorProcess(const CoordinatorProcess&) = delete;
  CoordinatorProcess& operator=(const CoordinatorProcess&) = delete;

  pid_t pid() const { return pid_; }
  // CPU time of every thread alive now, ns (schedstat: nanoseconds on the CPU).
  long long CpuNs() const;
  // Peak resident set so far, MB (VmHWM).
  double PeakRssMb() const;
  bool Alive() const;
  // SIGTERM, then waits (SIGKILL after `grace_s`); returns its exit status.
  int Stop(double grace_s = 20.0);

 private:
  pid_t pid_ = -1;
};

}  // namespace hopsweep::bench
