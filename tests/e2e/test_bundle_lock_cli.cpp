// Two `map update`s of one bundle at once (issue 18 row 2): the bundle is
// locked for the whole load-modify-save, so both days are applied (the
// second waits, --wait) or the second fails clearly ("locked by PID N
// since T"); a day is never lost silently. 8 rounds (4 in the short
// variant: each pairing of who starts first and --wait once) with seeded
// start offsets; the outcome is checked, never the timing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>

#include "cli.h"
#include "evermap/map/map_bundle.h"
#include "process.h"
#include "store_fixtures.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::string Shipped(const std::string& name) { return (SourceDir() / "rawlogs" / name).string(); }
std::string MapIni() { return (SourceDir() / "ini" / "map.ini").string(); }

// The days (day numbers) applied to a bundle, from `map info --json`.
std::vector<int64_t> AppliedDays(const fs::path& bundle) {
  const auto r = Evermap("map info --json --map " + ShellQuote(bundle.string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  const auto j = nlohmann::json::parse(r.out);
  return j.at("applied_days").get<std::vector<int64_t>>();
}

// The day number a rawlog adds to a fresh copy of `base`, applied alone.
int64_t DayOf(const fs::path& base, const std::string& rawlog, const TempDir& dir) {
  const fs::path copy = dir / ("single-" + fs::path(rawlog).stem().string() + ".evmap");
  fs::copy(base, copy, fs::copy_options::recursive);
  const auto r = EvermapWithoutLeakCheck("map update --quiet --map " + ShellQuote(copy.string()) + " --rawlog " +
                                         ShellQuote(rawlog) + " --ini " + ShellQuote(MapIni()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::vector<int64_t> days = AppliedDays(copy);
  EXPECT_EQ(days.size(), 1u);
  return days.empty() ? -1 : days.front();
}

TEST(BundleLockCli, ConcurrentUpdatesApplyBothDaysOrFailClearly) {
  TempDir dir;
  const fs::path base = dir / "base.evmap";
  const auto build = EvermapWithoutLeakCheck("map build --quiet --rawlog " + ShellQuote(Shipped("teach.rawlog")) +
                                             " --ini " + ShellQuote(MapIni()) + " -o " + ShellQuote(base.string()));
  ASSERT_EQ(build.exit_code, 0) << build.err;
  ASSERT_TRUE(AppliedDays(base).empty());
  const std::string rawlogs[2] = {Shipped("route_day2.rawlog"), Shipped("route_day29.rawlog")};
  const int64_t days[2] = {DayOf(base, rawlogs[0], dir), DayOf(base, rawlogs[1], dir)};
  ASSERT_NE(days[0], days[1]);

  std::mt19937 rng(18);
  std::uniform_int_distribution<int> offset_ms(0, 300);
  int failed_clearly = 0, waited = 0;
  const int rounds = ShortTestScale() ? 4 : 8;
  for (int round = 0; round < rounds; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const fs::path bundle = dir / ("round" + std::to_string(round) + ".evmap");
    fs::copy(base, bundle, fs::copy_options::recursive);
    const int first = round % 2;  // which day starts first
    const bool both_wait = (round / 2) % 2 == 1;  // rounds 2, 3, 6, 7, ...: --wait
    const auto args = [&](int which, bool wait) {
      std::vector<std::string> a = {"map", "update", "--map", bundle.string(), "--rawlog",
                                    rawlogs[which], "--ini", MapIni()};
      if (wait) a.push_back("--wait");
      return a;
    };
    const std::string tag = dir.path().string() + "/r" + std::to_string(round);
    EvermapProcess a(args(first, both_wait), tag + "a.out", tag + "a.err");
    std::this_thread::sleep_for(std::chrono::milliseconds(offset_ms(rng)));
    EvermapProcess b(args(1 - first, both_wait), tag + "b.out", tag + "b.err");
    const int code_a = a.Wait(), code_b = b.Wait();

    const std::vector<int64_t> applied = AppliedDays(bundle);
    const auto has = [&](int64_t day) { return std::find(applied.begin(), applied.end(), day) != applied.end(); };
    for (const auto& [code, which, process] :
         {std::tuple{code_a, first, &a}, std::tuple{code_b, 1 - first, &b}}) {
      if (code == 0) {
        EXPECT_TRUE(has(days[which])) << "exit 0 but day " << days[which] << " is not in the bundle";
      } else {
        EXPECT_EQ(code, 1) << process->Err();
        EXPECT_NE(process->Err().find(" is locked by PID "), std::string::npos) << process->Err();
        EXPECT_NE(process->Err().find(" since "), std::string::npos) << process->Err();
        EXPECT_FALSE(has(days[which]));
        ++failed_clearly;
      }
    }
    EXPECT_TRUE(code_a == 0 || code_b == 0) << "one of them must have run";
    if (both_wait) {
      EXPECT_EQ(code_a, 0) << a.Err();
      EXPECT_EQ(code_b, 0) << b.Err();
      EXPECT_EQ(applied.size(), 2u) << "--wait: both days applied";
      waited += (a.Err() + b.Err()).find("waiting for it (--wait)") != std::string::npos;
    }
    EXPECT_EQ(applied.size(), static_cast<size_t>((code_a == 0) + (code_b == 0)));
    fs::remove_all(bundle);
  }
  // Outcome counts, for the log (they depend on scheduling, not asserted).
  std::cout << "[ lock    ] " << failed_clearly << " updates refused as locked, " << waited
            << " waited for the lock, in " << rounds << " rounds\n";
}

// Readers take no lock and must never see a mixture of two versions: loads
// running while another thread saves the bundle over and over all succeed
// and return one of the saved maps.
TEST(BundleLockCli, ReadersSeeACompleteVersionWhileSavesReplaceTheBundle) {
  TempDir dir;
  const std::string bundle = (dir / "busy.evmap").string();
  const map::HybridMap maps[2] = {MakeSyntheticMap({.nodes = 5, .features_per_node = 40, .seed = 51}),
                                  MakeSyntheticMap({.nodes = 8, .features_per_node = 40, .seed = 52})};
  map::SaveBundle(maps[0], bundle);
  std::atomic<bool> saving{true};
  std::thread writer([&] {
    for (int i = 1; i <= 150; ++i) map::SaveBundle(maps[i % 2], bundle);
    saving = false;
  });
  int loads = 0, failures = 0;
  std::string first_failure;
  do {
    try {
      const map::HybridMap loaded = map::LoadBundle(bundle);
      EXPECT_TRUE(loaded == maps[0] || loaded == maps[1]);
    } catch (const std::exception& e) {
      if (failures++ == 0) first_failure = e.what();
    }
    ++loads;
  } while (saving);
  writer.join();
  EXPECT_EQ(failures, 0) << "of " << loads << " loads; first: " << first_failure;
  EXPECT_EQ(map::LoadBundle(bundle), maps[0]);  // the 150th save
}

}  // namespace
}  // namespace evermap::testing
