// A save killed (SIGKILL) after each step of SaveBundle leaves a loadable
// bundle: the previous map up to the first rename, the new one after the
// second; the next save cleans the leftovers. Deterministic: the child kills
// itself through SaveBundle's documented test hook, no timing involved.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "evermap/core/error.h"

#include "evermap/map/map_bundle.h"
#include "store_fixtures.h"
#include "test_files.h"

namespace evermap::map {
namespace {

namespace fs = std::filesystem;

// Runs SaveBundle(map, bundle) in a child that SIGKILLs itself after `step`.
// Returns the child's wait status.
int SaveInKilledChild(const HybridMap& map, const std::string& bundle, int step) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    SetSaveBundleKillStepForTesting(step);
    try {
      SaveBundle(map, bundle);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(3);  // the hook did not fire
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(BundleKill, KilledSaveLeavesALoadableBundle) {
  const HybridMap previous = testing::MakeSyntheticMap({.nodes = 4, .features_per_node = 30, .seed = 31});
  const HybridMap next = testing::MakeSyntheticMap({.nodes = 6, .features_per_node = 30, .seed = 32});
  const HybridMap after = testing::MakeSyntheticMap({.nodes = 3, .features_per_node = 30, .seed = 33});
  for (int step = 1; step <= 8; ++step) {
    SCOPED_TRACE("killed after step " + std::to_string(step));
    testing::TempDir dir;
    const std::string bundle = (dir / "office.evmap").string();
    SaveBundle(previous, bundle);

    const int status = SaveInKilledChild(next, bundle, step);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    ASSERT_EQ(WTERMSIG(status), SIGKILL);
    // Leftovers exist for most steps (that is what the test is about).
    if (step <= 7) {
      EXPECT_GT(Entries(dir.path()).size(), 1u);
    }

    // Up to renaming the old bundle aside (step 6) the previous map is what
    // loads; once the new one is in place (7, 8), the new one.
    const HybridMap& expected = step <= 6 ? previous : next;
    EXPECT_EQ(LoadBundle(bundle), expected);
    EXPECT_EQ(ReadBundleManifest(bundle).nodes, expected.nodes.size());

    // The next save succeeds and cleans up after the killed one.
    SaveBundle(after, bundle);
    EXPECT_EQ(LoadBundle(bundle), after);
    EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{"office.evmap"});
  }
}

TEST(BundleKill, KilledFirstSaveLeavesNoBundle) {
  testing::TempDir dir;
  const std::string bundle = (dir / "new.evmap").string();
  const HybridMap map = testing::MakeSyntheticMap({.nodes = 2, .seed = 34});
  const int status = SaveInKilledChild(map, bundle, 3);
  ASSERT_TRUE(WIFSIGNALED(status));
  // Nothing half-written is taken for a bundle.
  EXPECT_THROW(LoadBundle(bundle), IoError);
  SaveBundle(map, bundle);
  EXPECT_EQ(LoadBundle(bundle), map);
  EXPECT_EQ(Entries(dir.path()), std::vector<std::string>{"new.evmap"});
}

}  // namespace
}  // namespace evermap::map
