#include "worker/crash_journal.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/scratch_dir.h"

// The crash journal in real processes: a child arms it and crashes (or is killed) while a guard
// names a job; the parent reads what it left.

namespace hopsweep::worker {
namespace {

enum class Death { kAbort, kSegfault, kKill, kAbortOutsideAJob };

// Forks a child that arms the journal at `path` and dies as told; returns its wait status.
int ChildDies(const std::string& path, Death death) {
  const pid_t pid = fork();
  if (pid == 0) {
    InstallCrashJournal(path);
    if (death == Death::kAbortOutsideAJob) {
      { const CrashGuard guard({"done-sweep", 1, 0}); }  // a job that ended before the crash
      std::abort();
    }
    const CrashGuard guard({"sweep-abc123", 7, 3});
    switch (death) {
      case Death::kAbort: std::abort();
      case Death::kSegfault: std::raise(SIGSEGV); break;
      case Death::kKill: std::raise(SIGKILL); break;
      default: break;
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(CrashJournalTest, ACrashWhileAGuardLivesRecordsItsJobAndTheCrashGoesOn) {
  hopsweep::testing::ScratchDir dir;
  const std::string path = dir.path() + "/w1.crash";
  for (Death death : {Death::kAbort, Death::kSegfault}) {
    const int status = ChildDies(path, death);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the crash still kills the process";
    EXPECT_EQ(WTERMSIG(status), death == Death::kAbort ? SIGABRT : SIGSEGV);
    const std::optional<protocol::JobRef> record = TakeCrashRecord(path);
    ASSERT_TRUE(record);
    EXPECT_EQ(*record, (protocol::JobRef{"sweep-abc123", 7, 3}));
    EXPECT_FALSE(std::filesystem::exists(path)) << "read once, then removed";
    EXPECT_FALSE(TakeCrashRecord(path));
  }
}

TEST(CrashJournalTest, AKillOrACrashOutsideAJobLeavesNoRecord) {
  hopsweep::testing::ScratchDir dir;
  const std::string path = dir.path() + "/w1.crash";
  EXPECT_EQ(WTERMSIG(ChildDies(path, Death::kKill)), SIGKILL);
  EXPECT_FALSE(TakeCrashRecord(path)) << "a kill -9 is no evidence against the job";
  EXPECT_EQ(WTERMSIG(ChildDies(path, Death::kAbortOutsideAJob)), SIGABRT);
  EXPECT_FALSE(TakeCrashRecord(path)) << "no job was being computed";
}

}  // namespace
}  // namespace hopsweep::worker
