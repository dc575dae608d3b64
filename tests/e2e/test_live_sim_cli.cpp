// The simulator as a hardware driver end to end (issue 17): `evermap live`
// over CEvermapSimSensor localises the streamed panoramas of a route in the
// office to the nodes of a map taught in the same world (ground truth from
// the GROUND_TRUTH poses of its own recording); rawlog-grabber records the
// driver through its -p plugin option; SIGTERM at seeded random moments
// leaves a readable rawlog and the map untouched.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "live_fixtures.h"
#include "evermap/core/time.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_bundle.h"
#include "process.h"
#include "sim_keyframes.h"
#include "taught_map.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

// The sanitizer runtimes this test process runs with (none in the normal
// build), as an LD_PRELOAD list: the plugin, built like the test, needs them
// loaded first in rawlog-grabber, which is not instrumented.
std::string SanitizerRuntimes() {
  std::ifstream maps("/proc/self/maps");
  std::vector<std::string> found;
  for (std::string line; std::getline(maps, line);) {
    const size_t slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const std::string name = fs::path(path).filename().string();
    if (name.rfind("libasan.so", 0) != 0 && name.rfind("libubsan.so", 0) != 0) continue;
    if (std::find(found.begin(), found.end(), path) == found.end()) found.push_back(path);
  }
  std::string list;
  for (const std::string& path : found) list += (list.empty() ? "" : ":") + path;
  return list;
}

// rawlog-grabber with a pipe on stdin (it polls stdin for a key; /dev/null
// reads as one at once), in `dir`; returns its exit status once it ends,
// which it does when the simulated scenario is over.
int RunRawlogGrabber(const fs::path& dir, const std::vector<std::string>& args, const fs::path& log,
                     const std::string& sanitizer_runtimes) {
  int in[2];
  if (::pipe(in) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(in[1]);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || ::chdir(dir.c_str()) != 0) ::_exit(126);
    ::dup2(in[0], 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    // A sanitizer build's plugin needs its runtime loaded first.
    if (!sanitizer_runtimes.empty()) {
      ::setenv("LD_PRELOAD", sanitizer_runtimes.c_str(), 1);
      ::setenv("ASAN_OPTIONS", "detect_leaks=0:verify_asan_link_order=0", 1);
    }
    std::vector<std::string> text = {"rawlog-grabber"};
    text.insert(text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : text) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp("rawlog-grabber", argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(in[1]);  // held open until the end: no key press
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

class LiveSimCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = (dir_->path() / "office.evmap").string();
    nodes_ = new std::map<int, Pose2D>;
    BuildTeachMap(map_, (SourceDir() / "ini/map.ini").string(), *nodes_);
  }
  static void TearDownTestSuite() {
    delete nodes_;
    delete dir_;
  }

  // A grabber INI with the simulator driving the route loop once on day 2
  // (people at their desks), ten times faster than real time.
  static fs::path WriteIni(const fs::path& dir, const std::string& sensors = "panorama,odometry") {
    fs::create_directories(dir);
    const fs::path ini = dir / "live.ini";
    std::ofstream(ini) << "[global]\nrawlog_prefix = " << (dir / "sim").string()
                       << "\ntime_between_launches = 0\n\n[SIM]\ndriver = CEvermapSimSensor\nprocess_rate = 50\n"
                       << "world = " << (SourceDir() / "ini/worlds/office.ini").string()
                       << "\nstart = 2026-11-03T10:00\ntime_factor = 10\nscenario = route\nsensors = " << sensors
                       << "\npanorama_period_s = 1.5\n";
    return ini;
  }

  static std::vector<std::string> LiveArgs(const fs::path& ini) {
    return {"live", "--ini", ini.string(), "--map", map_, "--map-ini", (SourceDir() / "ini/map.ini").string()};
  }

  static std::string Shell(const std::vector<std::string>& args) {
    std::string s;
    for (const std::string& a : args) s += (s.empty() ? "" : " ") + ShellQuote(a);
    return s;
  }

  // The map node nearest to a true position (and the distance to the next).
  static std::pair<int, int> NearestTwo(const Pose2D& p) {
    int best = -1, second = -1;
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    for (const auto& [id, n] : *nodes_) {
      const double d = std::hypot(n.x - p.x, n.y - p.y);
      if (d < d1) {
        second = best;
        d2 = d1;
        best = id;
        d1 = d;
      } else if (d < d2) {
        second = id;
        d2 = d;
      }
    }
    return {best, second};
  }

  static TempDir* dir_;
  static std::string map_;
  static std::map<int, Pose2D>* nodes_;
};
TempDir* LiveSimCli::dir_ = nullptr;
std::string LiveSimCli::map_;
std::map<int, Pose2D>* LiveSimCli::nodes_ = nullptr;

TEST_F(LiveSimCli, StreamedPanoramasLocaliseToTheNodesWhereTheRobotIs) {
  const fs::path run = dir_->path() / "localise";
  const fs::path lines = run / "results.jsonl";
  const auto r = EvermapWithoutLeakCheck(Shell(LiveArgs(WriteIni(run))) + " --json-lines " + ShellQuote(lines.string()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("the simulated route scenario ended after"), std::string::npos) << r.out;

  // Ground truth: the GROUND_TRUTH pose in force at each recorded panorama.
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  const map::testing::SimRun truth = map::testing::ReadSimRawlog(recorded[0].string());
  std::map<std::string, Pose2D> at;
  for (size_t k = 0; k < truth.keyframes.size(); ++k) at[FormatIsoUtc(truth.keyframes[k].stamp)] = truth.truth[k];

  const auto results = JsonLines(lines);
  ASSERT_GE(results.size(), 35u);  // the ~57 s loop, a panorama every 1.5 s
  ASSERT_EQ(results.size(), truth.keyframes.size());
  size_t nearest = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    SCOPED_TRACE("panorama " + std::to_string(i) + " " + results[i].dump());
    const std::string stamp = results[i]["stamp"].get<std::string>();
    ASSERT_EQ(at.count(stamp), 1u);
    if (i > 0) {
      EXPECT_GT(stamp, results[i - 1]["stamp"].get<std::string>());
    }
    ASSERT_FALSE(results[i]["best_node"].is_null());
    const int node = results[i]["best_node"].get<int>();
    const auto [first, second] = NearestTwo(at[stamp]);
    // Between two nodes either is right; most frames are nearest their node.
    EXPECT_TRUE(node == first || node == second) << "nearest " << first << ", then " << second;
    nearest += node == first ? 1 : 0;
  }
  EXPECT_GE(static_cast<double>(nearest), 0.8 * static_cast<double>(results.size()));
  RecordProperty("panoramas", static_cast<int>(results.size()));
  RecordProperty("nearest_node", static_cast<int>(nearest));
}

TEST_F(LiveSimCli, ShippedSimIniRuns) {
  // ini/live_sim.ini names the world `office` (ini/worlds/office.ini): run
  // it from the source tree, with --record keeping the recording out of it.
  const fs::path run = dir_->path() / "shipped";
  fs::create_directories(run);
  const auto r = RunCommand("cd " + ShellQuote(SourceDir().string()) + " && LSAN_OPTIONS=detect_leaks=0 " +
                            ShellQuote(EvermapBinary()) + " " +
                            Shell({"live", "--ini", "ini/live_sim.ini", "--map", map_, "--map-ini", "ini/map.ini",
                                   "--record", run.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // The ~57 s loop with a panorama every second, every one localised.
  const size_t at = r.out.find(" panoramas localised");
  ASSERT_NE(at, std::string::npos) << r.out;
  const size_t line = r.out.rfind('\n', at) + 1;
  int localised = 0, panoramas = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + line, "%d / %d", &localised, &panoramas), 2) << r.out;
  EXPECT_GE(panoramas, 50) << r.out;
  EXPECT_EQ(localised, panoramas) << r.out;
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0].filename().string().rfind("evermap_sim_", 0), 0u);
  const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  std::map<std::string, int> counts;
  const auto j = nlohmann::json::parse(info.out);
  for (const auto& s : j["sensors"]) counts[s["label"].get<std::string>()] = s["count"].get<int>();
  EXPECT_EQ(counts["PANO"], panoramas);
  EXPECT_GT(counts["RGBD"], 20);
  EXPECT_GT(counts["SONAR"], 250);
}

TEST_F(LiveSimCli, RawlogGrabberRecordsTheDriverThroughItsPluginOption) {
  const fs::path run = dir_->path() / "grabber";
  const fs::path ini = WriteIni(run, "panorama,rgbd,sonar,odometry");
  std::ofstream(ini, std::ios::app) << "rgbd_period_s = 3\n";
  const fs::path log = run / "grabber.log";
  const std::string plugin = (BinaryDir() / "lib" / "libevermap_sim_sensor.so").string();
  const std::string runtimes = SanitizerRuntimes();
  const int code = RunRawlogGrabber(run, {"-p", plugin, ini.string()}, log, runtimes);
  const std::string text = [&] {
    const auto bytes = ReadBytes(log);
    return std::string(bytes.begin(), bytes.end());
  }();
  EXPECT_EQ(code, 0) << text;
  EXPECT_NE(text.find("the simulated route scenario ended after"), std::string::npos) << text;
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u) << text;
  const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["status"], "clean") << info.out;
  std::map<std::string, int> counts;
  for (const auto& s : j["sensors"]) counts[s["label"].get<std::string>()] = s["count"].get<int>();
  // rawlog-grabber 2.5.8 writes only half of what is pending when it stops,
  // so the last second or two of the loop may be missing.
  EXPECT_GT(counts["PANO"], 25) << info.out;
  EXPECT_GT(counts["RGBD"], 12) << info.out;
  EXPECT_GT(counts["SONAR"], 200) << info.out;
  EXPECT_GT(counts["ODOMETRY"], 400) << info.out;
  // Ground truth and odometry come in pairs (one may be cut off at the end).
  EXPECT_NEAR(counts["GROUND_TRUTH"], counts["ODOMETRY"], 1) << info.out;
}

TEST_F(LiveSimCli, SigtermAtRandomMomentsLeavesAReadableRawlogAndTheMapUnchanged) {
  const auto before = TreeBytes(map_);
  std::mt19937 rng(20261103);
  std::uniform_int_distribution<int> delay_ms(0, 4500);
  int recordings = 0;
  for (int i = 0; i < 5; ++i) {
    const int delay = delay_ms(rng);
    SCOPED_TRACE("run " + std::to_string(i) + ", SIGTERM " + std::to_string(delay) + " ms after the recording began");
    const fs::path run = dir_->path() / ("sigterm" + std::to_string(i));
    EvermapProcess p(LiveArgs(WriteIni(run)), run / "out.txt", run / "err.txt");
    while (p.Running() && p.Out().find("recording ") == std::string::npos) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    p.Signal(SIGTERM);
    EXPECT_EQ(p.Wait(), 143) << p.Out() << p.Err();
    EXPECT_NE(p.Err().find("terminated (SIGTERM)"), std::string::npos) << p.Err();
    const auto recorded = RawlogsIn(run);
    ASSERT_LE(recorded.size(), 1u);  // none if nothing had arrived yet
    for (const fs::path& rawlog : recorded) {
      ++recordings;
      const auto info = Evermap("rawlog info " + ShellQuote(rawlog.string()) + " --json");
      ASSERT_EQ(info.exit_code, 0) << info.err;
      EXPECT_EQ(nlohmann::json::parse(info.out)["status"], "clean") << info.out;
    }
    EXPECT_EQ(TreeBytes(map_), before);
  }
  EXPECT_GE(recordings, 4);
  EXPECT_NO_THROW(map::LoadBundle(map_));
}

}  // namespace
}  // namespace evermap::testing
