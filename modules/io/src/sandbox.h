// Runs untrusted decoding in a forked child process with resource limits.
//
// The child gets a bounded address space (so a hostile size field fails an
// allocation instead of exhausting the machine), no core dumps, and default
// dispositions for crash signals (so a crash ends only the child). It sends
// length-prefixed messages to the parent through a pipe; the parent stops it
// when it makes no progress for the stall timeout.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace evermap::io {

struct SandboxLimits {
  uint64_t extra_address_space_bytes = uint64_t{4} << 30;
  double stall_timeout_s = 120.0;
};

// The child's end of the pipe.
class MessageSink {
 public:
  explicit MessageSink(int fd) : fd_(fd) {}
  // Writes one message; returns false when the parent has gone away.
  bool Send(std::span<const uint8_t> message);

 private:
  int fd_;
};

struct SandboxExit {
  enum class Kind { kExited, kSignaled, kStalled };
  Kind kind = Kind::kExited;
  int exit_code = 0;  // kExited
  int signal = 0;     // kSignaled
  // Sanitizer builds only: what the child wrote to stderr (its sanitizer
  // report when exit_code == kSandboxSanitizerReport).
  std::string child_stderr;
};

// True when a sanitizer report shows the decoder failing on bad data rather
// than an evermap bug: an allocation beyond the budget, or a fault whose
// innermost frames are in MRPT or OpenCV (uninstrumented) before any evermap
// frame.
bool ReportIsInForeignCode(const std::string& report);

// Exit code of a child whose work threw an unexpected exception.
inline constexpr int kSandboxUncaughtException = 70;
// Exit code AddressSanitizer uses in evermap builds (cmake/sanitizer_defaults.cpp).
inline constexpr int kSandboxSanitizerReport = 86;

// Forks; the child runs `child_main` and exits. The parent calls
// `on_message` for every message received, in order, then reaps the child.
// Throws IoError when the process or pipe cannot be created.
SandboxExit RunSandboxed(const SandboxLimits& limits,
                         const std::function<void(MessageSink&)>& child_main,
                         const std::function<void(std::span<const uint8_t>)>& on_message);

}  // namespace evermap::io
