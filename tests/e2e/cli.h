// Runs the built `evermap` binary for end-to-end tests.
#pragma once

#include <string>

#include "test_files.h"

namespace evermap::testing {

inline std::string EvermapBinary() { return (BinaryDir() / "bin" / "evermap").string(); }

// Runs `evermap <args>` (args are passed to /bin/sh as written).
inline CommandResult Evermap(const std::string& args) {
  return RunCommand(ShellQuote(EvermapBinary()) + " " + args);
}

}  // namespace evermap::testing
