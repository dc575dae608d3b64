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

// For commands that build or update maps: LeakSanitizer's exit-time tracer
// crashes ("Tracer caught signal 11", exit 86) when two `evermap map build`
// processes of the ASan build run at once, although each passes alone. Leak
// checks of that code run in-process (test_map_pipeline_sim, test_map_store,
// test_temporal); AddressSanitizer and UBSan stay on for the CLI.
inline CommandResult EvermapWithoutLeakCheck(const std::string& args) {
  return RunCommand("LSAN_OPTIONS=detect_leaks=0 " + ShellQuote(EvermapBinary()) + " " + args);
}

}  // namespace evermap::testing
