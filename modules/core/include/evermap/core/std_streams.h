// Write errors on the standard streams are errors of the command.
//
// A command that prints its result to a full disk (`>/dev/full`) or into a
// closed pipe (`| head -1`, with SIGPIPE ignored) must not exit 0: before
// exiting, the command line flushes stdout and stderr and, if any write to
// them failed, reports it and exits 1.
#pragma once

#include <optional>
#include <string>

namespace evermap {

// Flushes std::cout/std::cerr and stdout/stderr. The message, e.g.
// "cannot write to standard output: No space left on device", when a write
// to either failed at any time since the program started; std::nullopt when
// everything written arrived.
std::optional<std::string> FlushStandardStreams();

}  // namespace evermap
