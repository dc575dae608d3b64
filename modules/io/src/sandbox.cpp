#include "sandbox.h"

#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "evermap/core/error.h"

#if defined(__SANITIZE_ADDRESS__)
#define EVERMAP_SANDBOX_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EVERMAP_SANDBOX_ASAN 1
#endif
#endif

namespace evermap::io {
namespace {

constexpr uint32_t kMaxMessage = 64u << 20;

bool WriteAll(int fd, const uint8_t* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// Virtual memory the process already has mapped (shared libraries...).
[[maybe_unused]] uint64_t CurrentAddressSpace() {
  std::ifstream statm("/proc/self/statm");
  uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void ChildMain(int fd, int stderr_fd, const SandboxLimits& limits,
                            const std::function<void(MessageSink&)>& child_main) {
  if (stderr_fd >= 0) ::dup2(stderr_fd, STDERR_FILENO);
  rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
#ifndef EVERMAP_SANDBOX_ASAN
  // AddressSanitizer reserves terabytes of shadow memory, so under ASan the
  // allocator limits of cmake/sanitizer_defaults.cpp play this role.
  const uint64_t cap = CurrentAddressSpace() + limits.extra_address_space_bytes;
  rlimit as{cap, cap};
  ::setrlimit(RLIMIT_AS, &as);
#else
  (void)limits;
#endif
  // A crash must end this process quietly, not run a handler inherited from
  // the parent (or a sanitizer's report on foreign code).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &dfl, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  int code = 0;
  try {
    MessageSink sink(fd);
    child_main(sink);
  } catch (...) {
    code = kSandboxUncaughtException;
  }
  ::close(fd);
  ::_exit(code);  // no atexit handlers, no static destructors of the parent
}

}  // namespace

bool ReportIsInForeignCode(const std::string& report) {
  // Running out of the allocation budget is how a hostile size field ends
  // under ASan (RLIMIT_AS cannot be used there): always the input's fault.
  for (const char* oom : {"allocator is out of memory", "allocation-size-too-big",
                          "requested allocation size", "SUMMARY: AddressSanitizer: out-of-memory"}) {
    if (report.find(oom) != std::string::npos) return true;
  }
  // Walk the first stack trace from the innermost frame: sanitizer runtime
  // and inlined standard-library frames say nothing; the first frame in MRPT
  // or OpenCV (the uninstrumented decoder, entered from evermap's
  // DecodeEntries) before any evermap frame means the decoder failed on bad
  // data; an evermap frame first means an evermap bug.
  size_t pos = report.find("    #0 ");
  while (pos != std::string::npos) {
    const size_t end = report.find('\n', pos);
    const std::string line = report.substr(pos, end == std::string::npos ? end : end - pos);
    if (line.find("/libmrpt-") != std::string::npos ||
        line.find("/libopencv_") != std::string::npos) {
      return true;
    }
    if (line.find(" in evermap::") != std::string::npos) return false;
    if (end == std::string::npos) break;
    pos = end + 1;
    if (report.compare(pos, 5, "    #") != 0) break;  // end of the first trace
  }
  return false;
}

bool MessageSink::Send(std::span<const uint8_t> message) {
  const auto size = static_cast<uint32_t>(message.size());
  uint8_t header[4];
  std::memcpy(header, &size, 4);
  return WriteAll(fd_, header, 4) && WriteAll(fd_, message.data(), message.size());
}

SandboxExit RunSandboxed(const SandboxLimits& limits,
                         const std::function<void(MessageSink&)>& child_main,
                         const std::function<void(std::span<const uint8_t>)>& on_message) {
  int fds[2];
  if (::pipe(fds) != 0) throw IoError(ErrnoMessage("cannot create a pipe", errno));
  // Under AddressSanitizer MRPT's (uninstrumented) crashes on bad data are
  // reported by ASan instead of ending in a signal: capture the child's
  // stderr so the parent can tell them from evermap bugs.
  std::FILE* child_stderr = nullptr;
#ifdef EVERMAP_SANDBOX_ASAN
  child_stderr = std::tmpfile();
#endif
  std::fflush(nullptr);  // do not duplicate buffered output in the child
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    if (child_stderr != nullptr) std::fclose(child_stderr);
    throw IoError(ErrnoMessage("cannot start the decoder process", err));
  }
  if (pid == 0) {
    ::close(fds[0]);
    ChildMain(fds[1], child_stderr != nullptr ? ::fileno(child_stderr) : -1, limits, child_main);
  }
  ::close(fds[1]);
  auto read_child_stderr = [&]() {
    std::string text;
    if (child_stderr == nullptr) return text;
    std::rewind(child_stderr);
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), child_stderr)) > 0) text.append(buf, n);
    std::fclose(child_stderr);
    child_stderr = nullptr;
    return text;
  };

  SandboxExit result;
  std::vector<uint8_t> buffer;
  uint8_t chunk[1 << 16];
  const int timeout_ms = static_cast<int>(limits.stall_timeout_s * 1000.0);
  bool stalled = false;
  bool broken = false;
  auto reap = [&] {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
  };
  try {
  while (true) {
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      stalled = true;
      break;
    }
    const ssize_t n = ::read(fds[0], chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    buffer.insert(buffer.end(), chunk, chunk + n);
    size_t used = 0;
    while (!broken && buffer.size() - used >= 4) {
      uint32_t size;
      std::memcpy(&size, buffer.data() + used, 4);
      if (size > kMaxMessage) {
        broken = true;
        break;
      }
      if (buffer.size() - used - 4 < size) break;
      on_message(std::span<const uint8_t>(buffer.data() + used + 4, size));
      used += 4 + size;
    }
    buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used));
    if (broken) break;
  }
  } catch (...) {  // the parent's callback failed: never leave the child behind
    ::kill(pid, SIGKILL);
    ::close(fds[0]);
    reap();
    read_child_stderr();
    throw;
  }
  if (stalled || broken) ::kill(pid, SIGKILL);
  ::close(fds[0]);
  const int status = reap();
  result.child_stderr = read_child_stderr();
  if (stalled) {
    result.kind = SandboxExit::Kind::kStalled;
  } else if (WIFSIGNALED(status)) {
    result.kind = SandboxExit::Kind::kSignaled;
    result.signal = WTERMSIG(status);
  } else {
    result.kind = SandboxExit::Kind::kExited;
    result.exit_code = WEXITSTATUS(status);
  }
  return result;
}

}  // namespace evermap::io
