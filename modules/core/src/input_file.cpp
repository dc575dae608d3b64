#include "evermap/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "evermap/core/error.h"

namespace evermap {
namespace {

const char* SpecialKind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string Expected(const InputRequest& request) { return ", expected " + std::string(request.expected); }

[[noreturn]] void CannotOpen(const std::string& path, const InputRequest& request, int error) {
  if (error == ENOENT) throw IoError(path + ": no such file" + Expected(request));
  if (error == EISDIR) throw IoError(path + ": is a directory" + Expected(request));
  throw IoError(path + ": cannot be opened for reading (" + std::strerror(error) + ")" + Expected(request));
}

// The type checks on a stat result; throws if `st` is not acceptable.
void CheckKind(const std::string& path, const InputRequest& request, const struct stat& st) {
  if (S_ISDIR(st.st_mode)) throw IoError(path + ": is a directory" + Expected(request));
  if (!S_ISREG(st.st_mode) && !request.streams_allowed) {
    throw IoError(path + ": is " + SpecialKind(st.st_mode) + Expected(request) + " (a regular file)");
  }
  if (S_ISREG(st.st_mode) && st.st_size == 0 && !request.empty_allowed) {
    throw DataError(path + ": is empty (0 bytes)" + Expected(request));
  }
}

}  // namespace

InputFile::InputFile(InputFile&& other) noexcept
    : fd_(other.fd_), regular_(other.regular_), size_(other.size_) {
  other.fd_ = -1;
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

int InputFile::Release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

InputFile OpenInputFile(const std::string& path, const InputRequest& request) {
  if (path.empty()) throw IoError("empty path" + Expected(request));
  // stat first: a FIFO that is refused must not be opened (open would wait
  // for a writer).
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) CannotOpen(path, request, errno);
  CheckKind(path, request, st);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) CannotOpen(path, request, errno);
  InputFile file(fd, false, 0);
  // The path may have changed between stat and open: check what was opened.
  if (::fstat(fd, &st) != 0) CannotOpen(path, request, errno);
  CheckKind(path, request, st);
  file.regular_ = S_ISREG(st.st_mode);
  file.size_ = file.regular_ ? static_cast<uint64_t>(st.st_size) : 0;
  return file;
}

}  // namespace evermap
