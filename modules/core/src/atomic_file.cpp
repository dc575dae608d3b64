#include "evermap/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>

#include "evermap/core/error.h"
#include "evermap/core/input_file.h"
#include "evermap/core/output_policy.h"

namespace evermap {

namespace {

// Writes smaller than this are collected before reaching write(2).
constexpr size_t kBufferSize = size_t{256} << 10;
// Largest single write(2)/read(2) request (Linux caps them near 2 GiB).
constexpr size_t kMaxIoChunk = size_t{1} << 30;

std::string DirectoryOf(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? std::string(".") : dir;
}

// The process umask without changing it (umask(2) can only be read by
// setting it, which would race with other threads creating files).
mode_t CurrentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      try {
        return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8)) & 0777;
      } catch (const std::exception&) {
        break;
      }
    }
  }
  const mode_t old = ::umask(022);
  ::umask(old);
  return old;
}

// Permission bits for the new file: those of the file being replaced, or
// what open(2) would give a newly created file.
mode_t TargetMode(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return st.st_mode & 07777;
  return 0666 & ~CurrentUmask();
}

class FdCloser {
 public:
  explicit FdCloser(int fd) : fd_(fd) {}
  ~FdCloser() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdCloser(const FdCloser&) = delete;
  FdCloser& operator=(const FdCloser&) = delete;

 private:
  int fd_;
};

void SyncDirectory(const std::string& dir, const std::string& path) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    throw IoError(ErrnoMessage(
        "wrote " + path + " but cannot open its directory " + dir + " to sync it", errno));
  }
  FdCloser closer(fd);
  // Some file systems cannot sync directories (EINVAL); nothing more can be
  // done there, and the rename itself has succeeded.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    throw IoError(ErrnoMessage("wrote " + path + " but cannot sync its directory " + dir, errno));
  }
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw UsageError("AtomicFileWriter: empty file name");
  const PathKind kind = ClassifyPath(path_);
  const bool stream_alias = IsStandardStreamAlias(path_) && kind != PathKind::kMissing;
  if (kind == PathKind::kSpecial || stream_alias) {
    // A device, FIFO or socket is the destination itself: write in place.
    // So is what /dev/stdout & co. name, even a regular file (truncated,
    // as a shell's `>` would); renaming would replace the alias itself.
    const int flags = O_WRONLY | O_CLOEXEC | O_NOCTTY | (kind == PathKind::kRegular ? O_TRUNC : 0);
    const int fd = ::open(path_.c_str(), flags);
    if (fd < 0) throw IoError(ErrnoMessage("cannot open " + path_ + " for writing", errno));
    fd_ = fd;
    in_place_ = true;
    return;
  }
  const mode_t mode = TargetMode(path_);
  std::string tmpl = path_ + ".tmp.XXXXXX";
  int fd = -1;
  {
    // No signal may end the process between creating and registering.
    const CriticalSection no_exit_here;
    fd = ::mkostemp(tmpl.data(), O_CLOEXEC);
    if (fd >= 0) temp_guard_ = TempPathGuard(tmpl, TempPathGuard::Kind::kFile);
  }
  if (fd < 0) {
    throw IoError(ErrnoMessage(
        "cannot create a temporary file in " + DirectoryOf(path_) + " to write " + path_, errno));
  }
  fd_ = fd;
  temp_path_ = std::move(tmpl);
  if (::fchmod(fd_, mode) != 0) {
    const int err = errno;
    const std::string what =
        "cannot set permissions of " + temp_path_ + " (to write " + path_ + ")";
    Discard();
    throw IoError(ErrnoMessage(what, err));
  }
}

AtomicFileWriter::~AtomicFileWriter() { Discard(); }

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&& other) noexcept
    : path_(std::move(other.path_)),
      temp_path_(std::exchange(other.temp_path_, std::string())),
      fd_(std::exchange(other.fd_, -1)),
      committed_(std::exchange(other.committed_, false)),
      failed_(std::exchange(other.failed_, false)),
      in_place_(std::exchange(other.in_place_, false)),
      bytes_written_(std::exchange(other.bytes_written_, 0)),
      temp_guard_(std::move(other.temp_guard_)),
      buffer_(std::move(other.buffer_)) {
  other.buffer_.clear();
}

AtomicFileWriter& AtomicFileWriter::operator=(AtomicFileWriter&& other) noexcept {
  if (this != &other) {
    Discard();
    path_ = std::move(other.path_);
    temp_path_ = std::exchange(other.temp_path_, std::string());
    fd_ = std::exchange(other.fd_, -1);
    committed_ = std::exchange(other.committed_, false);
    failed_ = std::exchange(other.failed_, false);
    in_place_ = std::exchange(other.in_place_, false);
    bytes_written_ = std::exchange(other.bytes_written_, 0);
    temp_guard_ = std::move(other.temp_guard_);
    buffer_ = std::move(other.buffer_);
    other.buffer_.clear();
  }
  return *this;
}

void AtomicFileWriter::Discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!committed_ && !temp_path_.empty()) {
    ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }
  temp_guard_.Release();
}

void AtomicFileWriter::Write(std::span<const uint8_t> bytes) {
  if (fd_ < 0 || failed_) {
    throw UsageError("AtomicFileWriter: write to " + path_ +
                     " after Commit(), a failed write or a move");
  }
  if (bytes.empty()) return;
  if (bytes.size() >= kBufferSize) {
    Flush();
    WriteToFd(bytes.data(), bytes.size());
  } else {
    if (buffer_.size() + bytes.size() > kBufferSize) Flush();
    if (buffer_.capacity() < kBufferSize) buffer_.reserve(kBufferSize);
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  }
  bytes_written_ += bytes.size();
}

void AtomicFileWriter::Write(std::string_view bytes) {
  Write(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
}

void AtomicFileWriter::Flush() {
  if (buffer_.empty()) return;
  WriteToFd(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFileWriter::WriteToFd(const uint8_t* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, std::min(n, kMaxIoChunk));
    if (w < 0) {
      if (errno == EINTR) continue;
      failed_ = true;
      const int err = errno;
      throw IoError(in_place_ ? ErrnoMessage("cannot write " + path_, err)
                              : ErrnoMessage("cannot write " + path_ + " (temporary file " + temp_path_ + ")", err));
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
}

void AtomicFileWriter::Commit() {
  if (committed_) throw UsageError("AtomicFileWriter: " + path_ + " committed twice");
  if (fd_ < 0 || failed_) {
    throw UsageError("AtomicFileWriter: commit of " + path_ + " after a failed write or a move");
  }
  try {
    Flush();
  } catch (...) {
    failed_ = true;
    throw;
  }
  if (in_place_) {
    // Nothing to sync or rename: the bytes went to the device or FIFO.
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) {
      failed_ = true;
      throw IoError(ErrnoMessage("cannot close " + path_, errno));
    }
    committed_ = true;
    return;
  }
  if (::fsync(fd_) != 0) {
    failed_ = true;
    throw IoError(
        ErrnoMessage("cannot sync " + path_ + " (temporary file " + temp_path_ + ")", errno));
  }
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) {
    failed_ = true;
    throw IoError(
        ErrnoMessage("cannot close " + path_ + " (temporary file " + temp_path_ + ")", errno));
  }
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    failed_ = true;
    throw IoError(ErrnoMessage("cannot rename " + temp_path_ + " to " + path_, errno));
  }
  committed_ = true;
  temp_path_.clear();
  temp_guard_.Release();
  SyncDirectory(DirectoryOf(path_), path_);
}

void WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
  AtomicFileWriter writer(path);
  writer.Write(bytes);
  writer.Commit();
}

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFileWriter writer(path);
  writer.Write(bytes);
  writer.Commit();
}

std::vector<uint8_t> ReadFileBytes(const std::string& path, uint64_t max_bytes, std::string_view expected) {
  const InputFile file = OpenInputFile(path, {.expected = expected, .streams_allowed = true});
  return ReadOpenFile(file.fd(), path, max_bytes);
}

std::vector<uint8_t> ReadOpenFile(int fd, const std::string& path, uint64_t max_bytes) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw IoError(ErrnoMessage("cannot stat " + path, errno));
  if (S_ISDIR(st.st_mode)) throw IoError(ErrnoMessage("cannot read " + path, EISDIR));

  const std::string limit_text = "the limit of " + std::to_string(max_bytes) + " bytes";
  const auto too_large = [&](const std::string& size_text) {
    return DataError(path + " is " + size_text + ", larger than " + limit_text);
  };
  // One byte more than allowed is the most we ever hold: it proves the
  // limit was exceeded.
  const size_t cap = max_bytes >= std::numeric_limits<size_t>::max()
                         ? std::numeric_limits<size_t>::max()
                         : static_cast<size_t>(max_bytes) + 1;
  size_t initial = size_t{64} << 10;
  if (S_ISREG(st.st_mode)) {
    const auto size = static_cast<uint64_t>(st.st_size);
    if (size > max_bytes) throw too_large(std::to_string(size) + " bytes");
    initial = static_cast<size_t>(size) + 1;  // +1 so EOF is seen without growing
  }
  std::vector<uint8_t> out(std::min(initial, cap));
  size_t used = 0;
  for (;;) {
    if (used == out.size()) {
      if (used > max_bytes) throw too_large("more than " + std::to_string(max_bytes) + " bytes");
      out.resize(std::min(cap, std::max(out.size() * 2, size_t{64} << 10)));
    }
    const ssize_t r = ::read(fd, out.data() + used, std::min(out.size() - used, kMaxIoChunk));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw IoError(ErrnoMessage("cannot read " + path, errno));
    }
    if (r == 0) break;
    used += static_cast<size_t>(r);
  }
  if (used > max_bytes) throw too_large("more than " + std::to_string(max_bytes) + " bytes");
  out.resize(used);
  return out;
}

}  // namespace evermap
