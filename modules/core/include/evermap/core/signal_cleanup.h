// Temporary files removed when SIGINT or SIGTERM ends the process.
//
// Every temporary path evermap creates (the "<path>.tmp.XXXXXX" of
// AtomicFileWriter, the "<bundle>.tmp-<pid>" directory of a bundle save) is
// registered here for as long as it exists. The handlers installed by
// InstallSignalCleanup() remove the registered paths, write one line to
// stderr and _exit(128 + signal): 130 for SIGINT, 143 for SIGTERM. The
// outputs a command had already renamed into place, and the previous version
// of every output still being written, stay as they were.
//
// Async-signal safety: the registry is a fixed array of slots with atomic
// states, filled before the handler can need it; the handler only reads it
// and calls unlink/unlinkat/rmdir/open/getdents64/write/_exit. A registration
// that would not fit (more than kMaxTempPaths at once, or a path longer than
// kMaxTempPathBytes) is not recorded: the file is then only removed by its
// owner's destructor, as without a signal.
//
// A CriticalSection defers the signal (the handler records it and returns)
// until the section ends, so a bundle's two renames are never separated by
// the exit. The signal is then acted on when the outermost section closes.
#pragma once

#include <cstddef>
#include <string>

namespace evermap {

inline constexpr size_t kMaxTempPaths = 64;
inline constexpr size_t kMaxTempPathBytes = 4096;

// Installs the SIGINT and SIGTERM handlers (SA_RESTART) described above.
// Idempotent. Only the program's main() calls it; without it a registration
// costs a few atomic operations and nothing else happens.
void InstallSignalCleanup();

// Registers one temporary path for as long as the object lives. The
// destructor (or Release) unregisters it; it never deletes anything itself.
class TempPathGuard {
 public:
  enum class Kind { kFile, kDirectory };  // a directory is removed with its contents
  TempPathGuard() = default;
  TempPathGuard(const std::string& path, Kind kind);
  ~TempPathGuard() { Release(); }
  TempPathGuard(TempPathGuard&& other) noexcept;
  TempPathGuard& operator=(TempPathGuard&& other) noexcept;
  TempPathGuard(const TempPathGuard&) = delete;
  TempPathGuard& operator=(const TempPathGuard&) = delete;

  void Release() noexcept;
  bool registered() const { return slot_ >= 0; }

 private:
  int slot_ = -1;
};

// While one is alive (in any thread), SIGINT/SIGTERM are recorded rather
// than acted on; the last one to close acts on a recorded signal.
class CriticalSection {
 public:
  CriticalSection();
  ~CriticalSection();
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;
};

// Test hook: the paths currently registered (not async-signal-safe).
size_t RegisteredTempPathCountForTesting();

}  // namespace evermap
