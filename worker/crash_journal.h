#pragma once

#include <optional>
#include <string>

#include "core/protocol/messages.h"

// A worker's last word when it crashes: which job the crashing thread was computing, written to
// a file by a handler of the signals a crash raises (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT),
// read back by the worker when it is started again and reported to the coordinator as evidence
// against that job (docs/architecture.md, "Failures and quarantine"). A kill -9, an OOM kill or a
// lost machine leaves no record, so an infrastructure fault is never taken for a bad job.

namespace hopsweep::worker {

// Arms the handler for this process; `path` is where a crash is recorded. Once per process.
void InstallCrashJournal(const std::string& path);

// While one lives, a crash of the calling thread is recorded as a crash computing `job`.
class CrashGuard {
 public:
  explicit CrashGuard(const protocol::JobRef& job);
  ~CrashGuard();
  CrashGuard(const CrashGuard&) = delete;
  CrashGuard& operator=(const CrashGuard&) = delete;
};

// The job an earlier process crashed computing, if it left a record at `path`; the record is
// removed, so a crash is reported by one process only.
std::optional<protocol::JobRef> TakeCrashRecord(const std::string& path);

}  // namespace hopsweep::worker
