#include "evermap/core/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <utility>

#include "evermap/core/time.h"

namespace evermap {
namespace {

std::string NowIso() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  const int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count();
  std::string s = FormatIsoUtc(kUnixEpochTicks + ns / 100);
  return s;
}

void RecordHolder(int fd) {
  const std::string text = "PID " + std::to_string(::getpid()) + " since " + NowIso() + "\n";
  // Best effort: the record is only for messages; the lock is the flock.
  if (::ftruncate(fd, 0) != 0) return;
  const ssize_t w = ::pwrite(fd, text.data(), text.size(), 0);
  (void)w;
}

}  // namespace

std::string LockHolder(const std::string& lock_path) {
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "another process";
  char buf[128];
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 4) return "another process";
  std::string text(buf, static_cast<size_t>(n));
  if (text.rfind("PID ", 0) != 0) return "another process";
  if (const auto nl = text.find('\n'); nl != std::string::npos) text.resize(nl);
  return text;
}

FileLock::FileLock(const std::string& lock_path, const std::string& what, const FileLockOptions& options)
    : path_(lock_path) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw IoError(ErrnoMessage("cannot open the lock file " + path_ + " of " + what, errno));
  int rc = 0;
  while ((rc = ::flock(fd_, LOCK_EX | LOCK_NB)) != 0 && errno == EINTR) {
  }
  if (rc != 0 && errno == EWOULDBLOCK) {
    const std::string holder = LockHolder(path_);
    if (!options.wait) {
      ::close(fd_);
      fd_ = -1;
      throw LockedError(what + " is locked by " + holder + " (lock file " + path_ +
                        "); another evermap command is updating it: retry when it has finished, or give "
                        "--wait to wait for it");
    }
    if (options.on_wait) options.on_wait(holder);
    while ((rc = ::flock(fd_, LOCK_EX)) != 0 && errno == EINTR) {
    }
  }
  if (rc != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw IoError(ErrnoMessage("cannot lock " + path_ + " (the lock file of " + what + ")", err));
  }
  RecordHolder(fd_);
}

FileLock::FileLock(FileLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

FileLock::~FileLock() {
  // Closing the last descriptor releases the flock.
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace evermap
