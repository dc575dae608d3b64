#include "evermap/core/std_streams.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace evermap {
namespace {

// True if `stream` (and its C++ counterpart) had or has a write error;
// `reason` gets strerror of the failing flush when there is one.
bool Failed(std::ostream& cxx, std::FILE* c, std::string& reason) {
  // With sync_with_stdio (the default) flushing the C++ stream flushes the
  // C stream; errno then says why a write failed.
  errno = 0;
  cxx.flush();
  int err = errno;
  bool failed = !cxx.good();
  errno = 0;
  if (std::fflush(c) != 0) {
    failed = true;
    err = errno;
  }
  failed = failed || std::ferror(c) != 0;
  if (failed && err != 0) reason = std::strerror(err);
  return failed;
}

}  // namespace

std::optional<std::string> FlushStandardStreams() {
  std::string reason;
  if (Failed(std::cout, stdout, reason)) {
    return "cannot write to standard output" + (reason.empty() ? std::string() : ": " + reason);
  }
  if (Failed(std::cerr, stderr, reason)) {
    return "cannot write to standard error" + (reason.empty() ? std::string() : ": " + reason);
  }
  return std::nullopt;
}

}  // namespace evermap
