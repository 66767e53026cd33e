#include "core/store/db_files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/store/results_store.h"
#include "core/store/sqlite.h"
#include "tests/scratch_dir.h"

// The files beside a results database when its folder is shared with other local users (a
// Slurm $SHARED, a group folder): each attack is shown doing harm without the protection (the
// old behaviour, re-enacted with plain system calls) and refused with it.

namespace hopsweep::store {
namespace {

constexpr uid_t kNobody = 65534;  // Debian's `nobody`: an unprivileged local user

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

mode_t Mode(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(lstat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

std::string RefusalOf(const std::string& db) {
  try {
    ResultsStore store(db, ResultsStore::Access::kWrite);
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

class DbFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A folder every local user may write, like /tmp: the setting the attacks need.
    ASSERT_EQ(chmod(dir_.path().c_str(), 01777), 0);
    db_ = dir_.path() + "/results.db";
  }
  hopsweep::testing::ScratchDir dir_{"db_files"};
  std::string db_;
};

TEST_F(DbFilesTest, DatabaseWalShmAndLockAreOwnerOnlyWhateverTheUmask) {
  const mode_t old_umask = umask(0);  // files must be 0600 because the code asks, not by luck
  {
    ResultsStore store(db_, ResultsStore::Access::kWrite);
    store.Flush();
    for (const char* suffix : {"", "-wal", "-shm", ".lock"}) {
      EXPECT_EQ(Mode(db_ + suffix), 0600u) << db_ + suffix;
    }
  }
  umask(old_umask);
}

TEST_F(DbFilesTest, AnOlderBuildsWideOpenFilesAreNarrowed) {
  { ResultsStore store(db_, ResultsStore::Access::kWrite); }
  ASSERT_EQ(chmod(db_.c_str(), 0644), 0);
  ASSERT_EQ(chmod((db_ + ".lock").c_str(), 0644), 0);
  ResultsStore store(db_, ResultsStore::Access::kWrite);
  EXPECT_EQ(Mode(db_), 0600u);
  EXPECT_EQ(Mode(db_ + ".lock"), 0600u);
}

TEST_F(DbFilesTest, ASymlinkedDatabaseIsRefusedAndItsTargetKept) {
  const std::string victim = dir_.path() + "/someone-elses-file";
  Write(victim, "their data");
  ASSERT_EQ(symlink(victim.c_str(), db_.c_str()), 0);

  // Without the check, SQLite follows the link and turns the target into a database.
  const std::string copy = dir_.path() + "/copy";
  Write(copy, "");
  const std::string link2 = dir_.path() + "/unchecked.db";
  ASSERT_EQ(symlink(copy.c_str(), link2.c_str()), 0);
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open_v2(link2.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE t(x)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
  }
  EXPECT_EQ(Slurp(copy).rfind("SQLite format 3", 0), 0u) << "the unchecked open should write through the link";

  const std::string refusal = RefusalOf(db_);
  EXPECT_NE(refusal.find(db_), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("symbolic link"), std::string::npos) << refusal;
  EXPECT_EQ(Slurp(victim), "their data");
}

TEST_F(DbFilesTest, ASymlinkedLockIsRefusedAndItsTargetNotTruncated) {
  const std::string victim = dir_.path() + "/root-owned-config";
  Write(victim, "precious");
  const std::string lock = db_ + ".lock";
  ASSERT_EQ(symlink(victim.c_str(), lock.c_str()), 0);

  // What the unchecked lock did: open, follow, truncate, write a pid.
  const std::string other = dir_.path() + "/other-config";
  Write(other, "precious");
  const std::string link2 = dir_.path() + "/x.db.lock";
  ASSERT_EQ(symlink(other.c_str(), link2.c_str()), 0);
  const int fd = open(link2.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(ftruncate(fd, 0), 0);
  close(fd);
  EXPECT_EQ(Slurp(other), "") << "the unchecked lock should have truncated its target";

  const std::string refusal = RefusalOf(db_);
  EXPECT_NE(refusal.find(lock), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("symbolic link"), std::string::npos) << refusal;
  EXPECT_EQ(Slurp(victim), "precious");
}

TEST_F(DbFilesTest, PlantedWalAndShmLinksAreRefused) {
  const std::string victim = dir_.path() + "/victim";
  Write(victim, "keep");
  for (const char* suffix : {"-wal", "-shm"}) {
    ASSERT_EQ(symlink(victim.c_str(), (db_ + suffix).c_str()), 0);
    const std::string refusal = RefusalOf(db_);
    EXPECT_NE(refusal.find(db_ + suffix), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("symbolic link"), std::string::npos) << refusal;
    ASSERT_EQ(unlink((db_ + suffix).c_str()), 0);
  }
  EXPECT_EQ(Slurp(victim), "keep");
}

TEST_F(DbFilesTest, AnotherUsersFileIsRefused) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to give a file to another user";
  Write(db_, "");
  ASSERT_EQ(chown(db_.c_str(), kNobody, kNobody), 0);
  const std::string refusal = RefusalOf(db_);
  EXPECT_NE(refusal.find(db_), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("belongs to uid 65534"), std::string::npos) << refusal;
}

// A child process as `nobody` tries to hold a shared flock on the lock file, as the attack did.
// It reports through a pipe whether it holds the lock, then waits to be killed.
pid_t ForeignLocker(const std::string& lock, int* report) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    char held = 'n';
    if (setgid(kNobody) == 0 && setuid(kNobody) == 0) {
      const int fd = open(lock.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd >= 0 && flock(fd, LOCK_SH | LOCK_NB) == 0) held = 'y';
    }
    if (write(fds[1], &held, 1) != 1) _exit(2);
    pause();
    _exit(0);
  }
  close(fds[1]);
  *report = fds[0];
  return pid;
}

bool ForeignLockHeld(const std::string& lock, pid_t* pid) {
  int report = -1;
  *pid = ForeignLocker(lock, &report);
  char held = 'n';
  if (*pid < 0 || read(report, &held, 1) != 1) held = '?';
  close(report);
  return held == 'y';
}

void Stop(pid_t pid) {
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

TEST_F(DbFilesTest, AnotherLocalUserCannotBlockTheWriter) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root to act as another local user";
  { ResultsStore store(db_, ResultsStore::Access::kWrite); }
  const std::string lock = db_ + ".lock";

  // Harm without the protection: a lock file readable by others (0644, as older builds made it)
  // lets any local user hold a shared flock, and the writer cannot start.
  ASSERT_EQ(chmod(lock.c_str(), 0644), 0);
  pid_t attacker = -1;
  ASSERT_TRUE(ForeignLockHeld(lock, &attacker)) << "the attack should work on a 0644 lock";
  EXPECT_NE(RefusalOf(db_).find("in use by another writer"), std::string::npos);
  Stop(attacker);

  // With it: the writer left its lock 0600, the attacker cannot even open it, the writer starts.
  { ResultsStore store(db_, ResultsStore::Access::kWrite); }
  ASSERT_EQ(Mode(lock), 0600u);
  EXPECT_FALSE(ForeignLockHeld(lock, &attacker));
  EXPECT_EQ(RefusalOf(db_), "");
  Stop(attacker);
}

}  // namespace
}  // namespace hopsweep::store
