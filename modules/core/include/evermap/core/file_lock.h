// An exclusive lock held by one writer for the length of an update.
//
// The lock is flock(2) LOCK_EX on a lock file that stays on disk (it is never
// deleted: deleting a lock file lets two processes lock two different
// files). The kernel releases it when the holder closes it or ends, also on
// a crash or SIGKILL, so a stale lock cannot exist. The holder writes
// "PID <pid> since <ISO UTC time>" into the file, which is what a second
// writer reports. Readers take no lock: whatever they read must be complete
// on its own (files and bundles are renamed into place).
#pragma once

#include <functional>
#include <string>

#include "evermap/core/error.h"

namespace evermap {

// A second writer found the lock held (exit 1 like any IoError).
class LockedError : public IoError {
 public:
  using IoError::IoError;
};

struct FileLockOptions {
  // false: fail at once with LockedError; true: block until it is free.
  bool wait = false;
  // Called once, before blocking, with the holder ("PID 123 since T").
  std::function<void(const std::string& holder)> on_wait;
};

class FileLock {
 public:
  // Locks `lock_path` (created 0666 & ~umask if missing) on behalf of
  // `what` (the thing being updated, e.g. the bundle path). LockedError
  //   "<what> is locked by PID N since T (lock file <lock_path>); another
  //    evermap command is updating it: retry when it has finished, or give
  //    --wait to wait for it"
  // when held elsewhere and !options.wait; IoError if the lock file cannot
  // be opened or locked.
  FileLock(const std::string& lock_path, const std::string& what, const FileLockOptions& options = {});
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&&) = delete;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

// The holder recorded in a lock file ("PID 123 since T"), or "another
// process" when it cannot be read. For messages only.
std::string LockHolder(const std::string& lock_path);

}  // namespace evermap
