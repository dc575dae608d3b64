// SIGINT/SIGTERM during a long command (issue 18 row 16, second half): the
// command's temporary files go, it exits 130/143, and the previous output
// stays. CLI level with `sim record`; the bundle save in a forked child that
// signals itself after each step of SaveBundle (its documented test hook).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli.h"
#include "evermap/core/signal_cleanup.h"
#include "evermap/map/map_bundle.h"
#include "process.h"
#include "store_fixtures.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool HasTempFile(const fs::path& dir) {
  for (const std::string& name : Entries(dir)) {
    if (name.find(".tmp.") != std::string::npos) return true;
  }
  return false;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SignalCli, InterruptedRecordRemovesItsTemporaryFileAndKeepsTheOldRawlog) {
  for (const int signo : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signo == SIGINT ? "SIGINT" : "SIGTERM");
    TempDir dir;
    const fs::path rawlog = dir / "route.rawlog";
    std::ofstream(rawlog) << "the previous recording";
    EvermapProcess record({"sim", "record", "--world", (SourceDir() / "ini" / "worlds" / "office.ini").string(),
                           "--scenario", "route", "--start", "2026-11-02T08:00", "--days", "365", "-o",
                           rawlog.string()},
                          dir / "out", dir / "err");
    // Wait until the recording is under way (its temporary file exists).
    while (record.Running() && !HasTempFile(dir.path())) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(record.Running()) << "ended before it could be interrupted: " << record.Err();
    record.Signal(signo);
    EXPECT_EQ(record.Wait(), 128 + signo) << record.Err();
    EXPECT_FALSE(HasTempFile(dir.path())) << "temporary file left behind";
    EXPECT_EQ(Slurp(rawlog), "the previous recording");
    EXPECT_NE(record.Err().find("temporary files removed"), std::string::npos) << record.Err();
  }
}

// SaveBundle(next) in a child that sends itself `signo` after `step`.
int SaveInSignalledChild(const map::HybridMap& next, const std::string& bundle, int step, int signo) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    InstallSignalCleanup();
    map::SetSaveBundleSignalStepForTesting(step, signo);
    try {
      map::SaveBundle(next, bundle);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(3);  // the signal did not end the child
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(SignalCli, SignalledBundleSaveLeavesOneCompleteBundleAndNoTemporaryDirectory) {
  const map::HybridMap previous = MakeSyntheticMap({.nodes = 4, .features_per_node = 30, .seed = 41});
  const map::HybridMap next = MakeSyntheticMap({.nodes = 6, .features_per_node = 30, .seed = 42});
  for (int step = 1; step <= 8; ++step) {
    SCOPED_TRACE("SIGTERM after step " + std::to_string(step));
    TempDir dir;
    const std::string bundle = (dir / "office.evmap").string();
    map::SaveBundle(previous, bundle);
    std::ofstream(dir / "office.evmap" / "NOTES.txt") << "mine";

    const int status = SaveInSignalledChild(next, bundle, step, SIGTERM);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 143);
    EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{"office.evmap"}) << "no .tmp-/.old- sibling left";
    // Up to the swap the previous bundle stays; from the swap on (signals are
    // deferred during it) the new one is complete.
    EXPECT_EQ(map::LoadBundle(bundle), step <= 5 ? previous : next);
    EXPECT_EQ(Slurp(dir / "office.evmap" / "NOTES.txt"), "mine");
  }
}

}  // namespace
}  // namespace evermap::testing
