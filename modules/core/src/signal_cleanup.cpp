#include "evermap/core/signal_cleanup.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <utility>

namespace evermap {
namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  TempPathGuard::Kind kind = TempPathGuard::Kind::kFile;
  char path[kMaxTempPathBytes] = {};
};

Slot g_slots[kMaxTempPaths];
std::atomic<int> g_critical{0};
std::atomic<int> g_pending_signal{0};
std::atomic<bool> g_exiting{false};
std::atomic<bool> g_installed{false};

// The fixed part of a struct linux_dirent64 record; the name follows it.
struct Dirent64Header {
  uint64_t ino;
  int64_t off;
  unsigned short reclen;
  unsigned char type;
};
constexpr size_t kNameOffset = offsetof(Dirent64Header, type) + 1;

bool IsDotOrDotDot(const char* name) {
  return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
}

// Removes `name` (relative to `parent_fd`) with everything below it, using
// only async-signal-safe system calls. Depth-limited: a bundle's temporary
// directory holds files and, at most, the subfolders a user kept in it.
void RemoveTree(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || errno == ENOENT) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[2048];
  for (int pass = 0; pass < 4; ++pass) {
    bool removed_any = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long at = 0; at + static_cast<long>(kNameOffset) < n;) {
        unsigned short reclen = 0;
        std::memcpy(&reclen, buf + at + offsetof(Dirent64Header, reclen), sizeof reclen);
        if (reclen == 0) break;
        const char* entry = buf + at + kNameOffset;
        at += reclen;
        if (IsDotOrDotDot(entry)) continue;
        removed_any = true;
        if (::unlinkat(fd, entry, 0) != 0 && depth < 16) RemoveTree(fd, entry, depth + 1);
      }
    }
    if (!removed_any) break;
  }
  ::close(fd);
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

void WriteStderr(const char* text) {
  size_t n = std::strlen(text);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, text, n);
    if (w <= 0) return;
    text += w;
    n -= static_cast<size_t>(w);
  }
}

[[noreturn]] void CleanupAndExit(int signo) {
  for (Slot& slot : g_slots) {
    if (slot.state.load(std::memory_order_acquire) != kReady) continue;
    if (slot.kind == TempPathGuard::Kind::kDirectory) {
      RemoveTree(AT_FDCWD, slot.path, 0);
    } else {
      ::unlink(slot.path);
    }
  }
  WriteStderr(signo == SIGINT ? "evermap: interrupted (SIGINT); temporary files removed\n"
                              : "evermap: terminated (SIGTERM); temporary files removed\n");
  ::_exit(128 + signo);
}

void OnSignal(int signo) {
  if (g_critical.load() > 0) {
    g_pending_signal.store(signo);
    return;
  }
  // A second signal (or the same one in another thread) while cleaning up.
  if (g_exiting.exchange(true)) return;
  CleanupAndExit(signo);
}

}  // namespace

void InstallSignalCleanup() {
  if (g_installed.exchange(true)) return;
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sa.sa_flags = SA_RESTART;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

TempPathGuard::TempPathGuard(const std::string& path, Kind kind) {
  if (path.empty() || path.size() >= kMaxTempPathBytes) return;
  for (size_t i = 0; i < kMaxTempPaths; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    g_slots[i].kind = kind;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kReady, std::memory_order_release);
    slot_ = static_cast<int>(i);
    return;
  }
}

TempPathGuard::TempPathGuard(TempPathGuard&& other) noexcept : slot_(std::exchange(other.slot_, -1)) {}

TempPathGuard& TempPathGuard::operator=(TempPathGuard&& other) noexcept {
  if (this != &other) {
    Release();
    slot_ = std::exchange(other.slot_, -1);
  }
  return *this;
}

void TempPathGuard::Release() noexcept {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

CriticalSection::CriticalSection() { g_critical.fetch_add(1); }

CriticalSection::~CriticalSection() {
  if (g_critical.fetch_sub(1) == 1) {
    const int signo = g_pending_signal.exchange(0);
    if (signo != 0 && !g_exiting.exchange(true)) CleanupAndExit(signo);
  }
}

size_t RegisteredTempPathCountForTesting() {
  size_t n = 0;
  for (const Slot& slot : g_slots) n += slot.state.load() == kReady;
  return n;
}

}  // namespace evermap
