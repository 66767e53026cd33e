#include "worker/crash_journal.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>

namespace hopsweep::worker {
namespace {

// A record is "sweep_id\njob\nattempt\n"; a sweep id is a spec name and a 6-digit suffix, far
// below this. A record that does not fit is not armed (no report rather than a wrong one).
constexpr std::size_t kRecordBytes = 1024;

char g_path[4096] = {};
thread_local char t_record[kRecordBytes];
thread_local std::size_t t_record_len = 0;

constexpr int kCrashSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// Only async-signal-safe calls: open, write, close, signal, raise.
void OnCrash(int signal) {
  if (t_record_len > 0 && g_path[0] != '\0') {
    const int fd = open(g_path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) {
      const ssize_t ignored = write(fd, t_record, t_record_len);
      (void)ignored;
      close(fd);
    }
  }
  std::signal(signal, SIG_DFL);  // the crash goes on as it would have: core dump, exit status
  std::raise(signal);
}

}  // namespace

void InstallCrashJournal(const std::string& path) {
  if (path.size() >= sizeof g_path) return;
  std::memcpy(g_path, path.c_str(), path.size() + 1);
  struct sigaction action {};
  action.sa_handler = OnCrash;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (int signal : kCrashSignals) sigaction(signal, &action, nullptr);
}

CrashGuard::CrashGuard(const protocol::JobRef& job) {
  const int n = std::snprintf(t_record, sizeof t_record, "%s\n%llu\n%lu\n", job.sweep_id.c_str(),
                              static_cast<unsigned long long>(job.job), static_cast<unsigned long>(job.attempt));
  t_record_len = n > 0 && static_cast<std::size_t>(n) < sizeof t_record ? static_cast<std::size_t>(n) : 0;
}

CrashGuard::~CrashGuard() { t_record_len = 0; }

std::optional<protocol::JobRef> TakeCrashRecord(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  protocol::JobRef ref;
  const bool ok = static_cast<bool>(in >> ref.sweep_id >> ref.job >> ref.attempt);
  in.close();
  std::remove(path.c_str());
  if (!ok) return std::nullopt;
  return ref;
}

}  // namespace hopsweep::worker
