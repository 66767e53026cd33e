#include "client/remote/local_workers.h"

#include <chrono>
#include <csignal>
#include <cstring>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>


extern char** environ;

namespace hopsweep::client {
namespace {

constexpr auto kStopGrace = std::chrono::seconds(10);

}  // namespace

LocalWorkers::LocalWorkers(const std::string& program, int count, int threads_each, int domain_id,
                           const std::string& dds_profile, const std::vector<std::string>& identities) {
  for (int i = 0; i < count; ++i) {
    std::vector<std::string> args = {program, "--threads", std::to_string(threads_each),
                                     "--domain", std::to_string(domain_id), "--id",
                                     "local-" + std::to_string(getpid()) + "-" + std::to_string(i),
                                     "--identity", identities.at(static_cast<std::size_t>(i))};
    if (!dds_profile.empty()) {
      args.push_back("--dds-profile");
      args.push_back(dds_profile);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
    if (error != 0) {
      Stop();
      throw std::runtime_error("cannot start " + program + ": " + std::strerror(error));
    }
    pids_.push_back(pid);
  }
}

LocalWorkers::~LocalWorkers() { Stop(); }

int LocalWorkers::Alive() {
  int alive = 0;
  for (pid_t& pid : pids_) {
    if (pid <= 0) continue;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) pid = -1;
    else ++alive;
  }
  return alive;
}

void LocalWorkers::SignalStop() {
  for (pid_t pid : pids_) {
    if (pid > 0) kill(pid, SIGTERM);
  }
}

void LocalWorkers::Stop() {
  SignalStop();
  const auto deadline = std::chrono::steady_clock::now() + kStopGrace;
  while (Alive() > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (pid_t& pid : pids_) {
    if (pid <= 0) continue;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    pid = -1;
  }
  pids_.clear();
}

}  // namespace hopsweep::client
