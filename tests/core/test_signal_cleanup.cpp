// signal_cleanup.h: SIGINT/SIGTERM remove the registered temporary paths and
// exit 130/143; the previous output stays; a CriticalSection defers the
// signal. Each case runs in a forked child that signals itself, so nothing
// depends on timing.
#include "evermap/core/signal_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "evermap/core/atomic_file.h"
#include "test_files.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;

// Runs `body` in a child with the handlers installed; its wait status.
int InChild(const std::function<void()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    InstallSignalCleanup();
    body();
    ::_exit(3);  // the signal did not end the child
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

int ExitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(SignalCleanup, InterruptRemovesTheTemporaryFileAndKeepsTheOldOutput) {
  for (const int signo : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signo);
    testing::TempDir dir;
    const fs::path target = dir / "out.rawlog";
    std::ofstream(target) << "previous";
    const int status = InChild([&] {
      AtomicFileWriter w(target.string());
      w.Write(std::string(1 << 20, 'n'));
      ::raise(signo);
    });
    EXPECT_EQ(ExitCodeOf(status), 128 + signo);
    EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{"out.rawlog"}) << "no *.tmp.* left";
    EXPECT_EQ(Slurp(target), "previous");
  }
}

TEST(SignalCleanup, RegisteredDirectoryIsRemovedWithItsContents) {
  testing::TempDir dir;
  const fs::path tmp = dir / "m.evmap.tmp-123";
  const int status = InChild([&] {
    fs::create_directories(tmp / "kept" / "deeper");
    for (int i = 0; i < 300; ++i) std::ofstream(tmp / ("file" + std::to_string(i))) << i;  // several getdents batches
    std::ofstream(tmp / "kept" / "deeper" / "NOTES.txt") << "notes";
    fs::create_symlink("/nonexistent", tmp / "link");
    const TempPathGuard guard(tmp.string(), TempPathGuard::Kind::kDirectory);
    AtomicFileWriter inside((tmp / "manifest.json").string());
    inside.Write(std::string("{}"));
    ::raise(SIGTERM);
  });
  EXPECT_EQ(ExitCodeOf(status), 143);
  EXPECT_TRUE(Entries(dir.path()).empty());
}

TEST(SignalCleanup, CriticalSectionDefersTheSignalUntilItEnds) {
  testing::TempDir dir;
  const fs::path marker = dir / "finished";
  const fs::path tmp = dir / "x.tmp.1";
  const int status = InChild([&] {
    const TempPathGuard guard(tmp.string(), TempPathGuard::Kind::kFile);
    std::ofstream(tmp) << "temporary";
    {
      const CriticalSection outer;
      {
        const CriticalSection inner;
        ::raise(SIGINT);
      }
      std::ofstream(marker) << "the section ran to its end";
    }
    ::_exit(4);  // not reached: the signal takes effect when `outer` closes
  });
  EXPECT_EQ(ExitCodeOf(status), 130);
  EXPECT_TRUE(fs::exists(marker));
  EXPECT_FALSE(fs::exists(tmp));
}

TEST(SignalCleanup, UnregisteredPathsAreLeftAlone) {
  testing::TempDir dir;
  const fs::path committed = dir / "done.txt";
  const fs::path released = dir / "released.txt";
  const int status = InChild([&] {
    WriteFileAtomically(committed.string(), std::string("complete"));
    {
      TempPathGuard guard(released.string(), TempPathGuard::Kind::kFile);
      std::ofstream(released) << "kept";
      guard.Release();
    }
    ::raise(SIGTERM);
  });
  EXPECT_EQ(ExitCodeOf(status), 143);
  EXPECT_EQ(Slurp(committed), "complete");
  EXPECT_EQ(Slurp(released), "kept");
}

TEST(SignalCleanup, GuardsRegisterAndUnregister) {
  const size_t before = RegisteredTempPathCountForTesting();
  {
    TempPathGuard a("/tmp/evermap-test-a", TempPathGuard::Kind::kFile);
    EXPECT_TRUE(a.registered());
    EXPECT_EQ(RegisteredTempPathCountForTesting(), before + 1);
    TempPathGuard b(std::move(a));
    EXPECT_FALSE(a.registered());  // NOLINT(bugprone-use-after-move): moved-from state is specified
    EXPECT_EQ(RegisteredTempPathCountForTesting(), before + 1);
    TempPathGuard too_long(std::string(kMaxTempPathBytes, 'x'), TempPathGuard::Kind::kFile);
    EXPECT_FALSE(too_long.registered());
  }
  EXPECT_EQ(RegisteredTempPathCountForTesting(), before);
  testing::TempDir dir;
  {
    AtomicFileWriter w((dir / "f").string());
    EXPECT_EQ(RegisteredTempPathCountForTesting(), before + 1);
    w.Commit();
    EXPECT_EQ(RegisteredTempPathCountForTesting(), before);
  }
}

}  // namespace
}  // namespace evermap
