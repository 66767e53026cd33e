#include "core/store/db_files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/store/sqlite.h"

namespace hopsweep::store {
namespace {

constexpr mode_t kOwnerOnly = 0600;

[[noreturn]] void Refuse(const std::string& path, const std::string& why) {
  throw StoreError("refusing to write " + path + ": " + why);
}

std::string SystemError(const char* what) { return std::string(what) + " failed: " + std::strerror(errno); }

// The checks every prepared file passes, on an lstat() or fstat() of it.
void CheckOwnedRegular(const std::string& path, const struct stat& st) {
  if (S_ISLNK(st.st_mode)) Refuse(path, "it is a symbolic link (a results file is never written through one)");
  if (!S_ISREG(st.st_mode)) Refuse(path, "it is not a regular file");
  if (st.st_uid != geteuid()) {
    Refuse(path, "it belongs to uid " + std::to_string(st.st_uid) + ", not to this process's user (uid " +
                     std::to_string(geteuid()) + ")");
  }
}

}  // namespace

void PrepareOwnedFile(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, kOwnerOnly);
  if (fd >= 0) {
    close(fd);  // new: nobody, SQLite included, has it open yet
    return;
  }
  if (errno != EEXIST) Refuse(path, SystemError("create"));
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) Refuse(path, SystemError("lstat"));
  CheckOwnedRegular(path, st);
  if ((st.st_mode & 0077) != 0 && chmod(path.c_str(), kOwnerOnly) != 0) Refuse(path, SystemError("chmod 0600"));
}

void PrepareDatabaseFiles(const std::string& db_path) {
  PrepareOwnedFile(db_path);
  PrepareOwnedFile(db_path + "-wal");
  PrepareOwnedFile(db_path + "-shm");
}

ExclusiveFileLock::ExclusiveFileLock(const std::string& path) {
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, kOwnerOnly);
  if (fd_ < 0) {
    if (errno == ELOOP) Refuse(path, "it is a symbolic link (a results file is never written through one)");
    Refuse(path, SystemError("open"));
  }
  struct stat st {};
  if (fstat(fd_, &st) != 0) {
    const std::string why = SystemError("fstat");
    close(fd_);
    Refuse(path, why);
  }
  try {
    CheckOwnedRegular(path, st);
  } catch (...) {
    close(fd_);
    throw;
  }
  if ((st.st_mode & 0077) != 0) (void)fchmod(fd_, kOwnerOnly);  // an older build's 0644 lock
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char pid[32] = {};
    const ssize_t n = pread(fd_, pid, sizeof pid - 1, 0);
    holder_ = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "?";
    close(fd_);
    fd_ = -1;
    return;
  }
  held_ = true;
  const std::string self = std::to_string(getpid());
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, self.data(), self.size(), 0) < 0) {
    // The lock holds without the pid; only the message of a refused writer is poorer.
  }
}

ExclusiveFileLock::~ExclusiveFileLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

}  // namespace hopsweep::store
