#pragma once

#include <string>

// The files a results database writer creates beside it -- the database, SQLite's -wal and -shm,
// and the writer lock -- created 0600 and checked before anything is written through them: each
// must be a regular file (never followed through a symbolic link) owned by this process's
// effective user. A results folder may be shared (a Slurm $SHARED, a group project folder), and
// a file another local user planted there must not redirect or block the writer.

namespace hopsweep::store {

// Creates PATH with mode 0600 when it is absent (O_EXCL | O_NOFOLLOW), or checks the file that is
// there: not a symbolic link, a regular file, owned by geteuid(); a file of ours that is open to
// group or others (made by an older build) is narrowed to 0600. Throws StoreError naming the file
// and the reason. Opens nothing that stays open: closing a descriptor would drop the POSIX locks
// SQLite holds on the same file in this process, so existing files are only lstat()ed.
void PrepareOwnedFile(const std::string& path);

// The database and its -wal and -shm companions, prepared as above (SQLite gives files it creates
// later, such as a rollback journal, the database's own mode and owner).
void PrepareDatabaseFiles(const std::string& db_path);

// An exclusive, non-blocking flock on PATH (created 0600, checked as above, held open) for the
// lock's life. Nobody but its owner (and root) can open a 0600 file, so no other local user can
// take a shared lock on it and keep the writer from starting.
class ExclusiveFileLock {
 public:
  // Throws StoreError when PATH cannot be prepared; returns with held() false when another
  // process holds the lock, and holder() then says which process wrote its pid there.
  explicit ExclusiveFileLock(const std::string& path);
  ~ExclusiveFileLock();
  ExclusiveFileLock(const ExclusiveFileLock&) = delete;
  ExclusiveFileLock& operator=(const ExclusiveFileLock&) = delete;

  bool held() const { return held_; }
  const std::string& holder() const { return holder_; }

 private:
  int fd_ = -1;
  bool held_ = false;
  std::string holder_;
};

}  // namespace hopsweep::store
