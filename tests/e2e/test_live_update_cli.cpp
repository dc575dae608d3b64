// `evermap live --mode update` end to end without hardware: MRPT's
// CCameraSensor with grabber_type = rawlog replays a stream spanning two
// days (the shipped route days 2 and 29, one after the other, with their
// stamps) against a map built from the shipped teach run. Known truth:
// `evermap map update` over the run's own recording, on a copy of the same
// map. Also: the bundle lock during a run, SIGTERM at several moments (also
// at the day boundary, where the update runs), and runs that must not
// change the map at all.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "evermap/core/time.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_bundle.h"
#include "live_fixtures.h"
#include "process.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::string MapIni() { return (SourceDir() / "ini/map.ini").string(); }
std::string Shipped(const std::string& name) { return (SourceDir() / "rawlogs" / name).string(); }

// The fields `live` adds to the day object of `map update --json`.
nlohmann::json WithoutLiveFields(nlohmann::json j) {
  for (const char* key : {"event", "at", "map", "saved", "start", "nodes_updated", "added", "promoted", "forgotten"}) {
    j.erase(key);
  }
  return j;
}

std::vector<nlohmann::json> Events(const std::vector<nlohmann::json>& lines) {
  std::vector<nlohmann::json> out;
  for (const auto& j : lines) {
    if (j.contains("event")) out.push_back(j);
  }
  return out;
}

class LiveUpdateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto build = EvermapWithoutLeakCheck("map build --quiet --rawlog " + ShellQuote(Shipped("teach.rawlog")) +
                                               " --ini " + ShellQuote(MapIni()) + " -o " +
                                               ShellQuote((dir_->path() / "base.evmap").string()));
    ASSERT_EQ(build.exit_code, 0) << build.err;
    // Plain-observation rawlogs are a sequence of objects: one after the
    // other they are one rawlog of two days.
    std::vector<uint8_t> bytes = ReadBytes(Shipped("route_day2.rawlog"));
    const std::vector<uint8_t> day29 = ReadBytes(Shipped("route_day29.rawlog"));
    bytes.insert(bytes.end(), day29.begin(), day29.end());
    WriteBytes(dir_->path() / "two_days.rawlog", bytes);
  }
  static void TearDownTestSuite() { delete dir_; }

  static fs::path Base() { return dir_->path() / "base.evmap"; }
  static fs::path TwoDays() { return dir_->path() / "two_days.rawlog"; }

  // A fresh copy of the base map in a fresh run directory.
  static fs::path FreshMap(const fs::path& run) {
    fs::create_directories(run);
    const fs::path map = run / "office.evmap";
    fs::copy(Base(), map, fs::copy_options::recursive);
    return map;
  }

  static fs::path Ini(const fs::path& run, const fs::path& rawlog, double rate_hz) {
    const fs::path ini = run / "live.ini";
    WriteRawlogCameraIni(ini, run / "rec", rawlog, rate_hz);
    return ini;
  }

  static std::vector<std::string> LiveArgv(const fs::path& ini, const fs::path& map, const std::string& map_ini,
                                           const fs::path& json) {
    return {"live", "--ini", ini.string(), "--map", map.string(), "--map-ini", map_ini, "--mode", "update",
            "--json-lines", json.string()};
  }
  static std::string Line(const std::vector<std::string>& argv) {
    std::string s;
    for (const std::string& a : argv) s += (s.empty() ? "" : " ") + ShellQuote(a);
    return s;
  }

  // ini/map.ini with the line starting `key = ` replaced by `key = value`.
  static std::string MapIniWith(const fs::path& run, const std::string& key, const std::string& value) {
    std::ifstream in(MapIni());
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const size_t at = s.find("\n" + key + " = ");
    EXPECT_NE(at, std::string::npos) << key;
    if (at == std::string::npos) return MapIni();
    s.replace(at + 1, s.find('\n', at + 1) - at - 1, key + " = " + value);
    const fs::path ini = run / "map.ini";
    std::ofstream(ini) << s;
    return ini.string();
  }

  static std::vector<int64_t> AppliedDays(const fs::path& map) { return map::LoadBundle(map.string()).applied_days; }

  // Known truth for a live update: `map update --json` over the run's own
  // recording (the one rawlog in `run`), on a copy of the base map at
  // `offline_map`; `days` is its "days" array.
  static void UpdateOffline(const fs::path& run, const fs::path& offline_map, const std::string& map_ini,
                            nlohmann::json& days) {
    const auto recorded = RawlogsIn(run);
    ASSERT_EQ(recorded.size(), 1u);
    fs::copy(Base(), offline_map, fs::copy_options::recursive);
    const auto offline = EvermapWithoutLeakCheck("map update --json --map " + ShellQuote(offline_map.string()) +
                                                 " --rawlog " + ShellQuote(recorded[0].string()) + " --ini " +
                                                 ShellQuote(map_ini));
    ASSERT_EQ(offline.exit_code, 0) << offline.err;
    days = nlohmann::json::parse(offline.out)["days"];
  }

  static TempDir* dir_;
};
TempDir* LiveUpdateCli::dir_ = nullptr;

// The shipped configuration, and one that keeps only two views per node
// (so the stream drops candidates) with the static views for the printed
// localisation (the update still uses the adaptive ones).
struct Variant {
  std::string name;
  std::string views_per_node;  // empty: as shipped
  std::vector<std::string> extra;
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }  // the ctest name

class LiveUpdateTwoDays : public LiveUpdateCli, public ::testing::WithParamInterface<Variant> {};


TEST_P(LiveUpdateTwoDays, UpdatesTwiceAsOfflineMapUpdateOverTheRecording) {
  const Variant& v = GetParam();
  const fs::path run = dir_->path() / ("two_days_" + v.name);
  const fs::path map = FreshMap(run);
  const std::string map_ini = v.views_per_node.empty() ? MapIni() : MapIniWith(run, "views_per_node", v.views_per_node);
  const fs::path json = run / "out.jsonl";
  std::vector<std::string> argv = LiveArgv(Ini(run, TwoDays(), 50), map, map_ini, json);
  argv.insert(argv.end(), v.extra.begin(), v.extra.end());
  const auto live = EvermapWithoutLeakCheck(Line(argv));
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  EXPECT_NE(live.out.find("update day 2 (39 panoramas): 39 localised, 10 nodes updated"), std::string::npos)
      << live.out;
  EXPECT_NE(live.out.find("update day 29 (39 panoramas): 39 localised, 10 nodes updated"), std::string::npos)
      << live.out;
  EXPECT_NE(live.out.find("updates: 2 days applied, 0 skipped; " + map.string() + " saved 2 times"),
            std::string::npos)
      << live.out;

  // The day-2 update comes with the first day-29 panorama, before its
  // result; the day-29 one at the end of the stream.
  const auto lines = JsonLines(json);
  ASSERT_EQ(lines.size(), 80u);
  const auto events = Events(lines);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(lines[39], events[0]);
  EXPECT_EQ(lines[79], events[1]);
  EXPECT_EQ(events[0]["at"], "boundary");
  EXPECT_EQ(events[1]["at"], "exit");
  EXPECT_EQ(events[0]["day_since_teach"].get<int>(), 2);
  EXPECT_EQ(events[1]["day_since_teach"].get<int>(), 29);
  for (const auto& e : events) {
    EXPECT_EQ(e["saved"], true);
    EXPECT_EQ(e["views"].get<int>(), 39);
    EXPECT_EQ(e["nodes_updated"].get<size_t>(), e["nodes"].size());
    EXPECT_EQ(e["nodes_updated"].get<int>(), 10);
    EXPECT_GT(e["added"].get<int>(), 0);
  }
  EXPECT_GT(events[1]["forgotten"].get<int>(), 0);  // day 29 forgets features of day 2
  EXPECT_EQ(events[1]["start"], "2026-11-30T04:00:00.000Z");  // [map_update] day_boundary_h = 4
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i == 39 || i == 79) continue;
    EXPECT_FALSE(lines[i]["best_node"].is_null()) << i;
  }

  // Known truth: `map update` over the recording, on a copy of the map
  // before the run: the same days, node by node, and the same bundle files.
  const fs::path offline_map = run / "offline.evmap";
  nlohmann::json days;
  ASSERT_NO_FATAL_FAILURE(UpdateOffline(run, offline_map, map_ini, days));
  ASSERT_EQ(days.size(), 2u);
  EXPECT_EQ(WithoutLiveFields(events[0]), days[0]);
  EXPECT_EQ(WithoutLiveFields(events[1]), days[1]);
  for (const char* file : {"map.evmm", "nodes.evmn", "graph.graph"}) {
    EXPECT_EQ(ReadBytes(map / file), ReadBytes(offline_map / file)) << file;
  }
  const std::vector<int64_t> applied = AppliedDays(map);
  ASSERT_EQ(applied.size(), 2u);
  EXPECT_EQ(applied[0], events[0]["day"].get<int64_t>());
  EXPECT_EQ(applied[1], events[1]["day"].get<int64_t>());
}

INSTANTIATE_TEST_SUITE_P(Configs, LiveUpdateTwoDays,
                         ::testing::Values(Variant{"shipped", "", {}},
                                           Variant{"two_views_static_output", "2", {"--views", "static"}}),
                         [](const ::testing::TestParamInfo<Variant>& p) { return p.param.name; });

TEST_F(LiveUpdateCli, TheConfiguredDayBoundaryIsJudgedOnTheStamps) {
  // [map_update] day_boundary_h = 10.0085 (10:00:30.6 UTC) cuts each of the
  // two recorded runs (10:00:00 .. 10:00:57) in two: four days, each applied
  // when the stream crosses its end, as `map update` applies them.
  const fs::path run = dir_->path() / "boundary";
  const fs::path map = FreshMap(run);
  const std::string map_ini = MapIniWith(run, "day_boundary_h", "10.0085");
  const fs::path json = run / "out.jsonl";
  const auto live = EvermapWithoutLeakCheck(Line(LiveArgv(Ini(run, TwoDays(), 50), map, map_ini, json)));
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  EXPECT_NE(live.out.find("updates: 4 days applied, 0 skipped; " + map.string() + " saved 4 times"),
            std::string::npos)
      << live.out;
  const auto lines = JsonLines(json);
  const auto events = Events(lines);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(lines.size(), 78u + 4u);
  int views = 0;
  for (size_t i = 0; i < events.size(); ++i) {
    views += events[i]["views"].get<int>();
    EXPECT_GT(events[i]["views"].get<int>(), 5) << i;
    EXPECT_EQ(events[i]["at"], i + 1 < events.size() ? "boundary" : "exit") << i;
  }
  EXPECT_EQ(views, 78);
  EXPECT_EQ(events[1]["start"], "2026-11-03T10:00:30.600Z");

  const fs::path offline_map = run / "offline.evmap";
  nlohmann::json days;
  ASSERT_NO_FATAL_FAILURE(UpdateOffline(run, offline_map, map_ini, days));
  ASSERT_EQ(days.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(WithoutLiveFields(events[i]), days[i]) << i;
  for (const char* file : {"map.evmm", "nodes.evmn"}) {
    EXPECT_EQ(ReadBytes(map / file), ReadBytes(offline_map / file)) << file;
  }
}

TEST_F(LiveUpdateCli, AnAppliedDayIsSkippedAndTheMapUntouched) {
  const fs::path run = dir_->path() / "skipped";
  const fs::path map = FreshMap(run);
  const auto first = EvermapWithoutLeakCheck("map update --quiet --map " + ShellQuote(map.string()) + " --rawlog " +
                                             ShellQuote(Shipped("route_day2.rawlog")) + " --ini " +
                                             ShellQuote(MapIni()));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto before = TreeBytes(map);
  const fs::path json = run / "out.jsonl";
  const auto live = EvermapWithoutLeakCheck(Line(LiveArgv(Ini(run, Shipped("route_day2.rawlog"), 50), map,
                                                          MapIni(), json)));
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  EXPECT_NE(live.out.find("update day 2 (39 panoramas): already applied, skipped"), std::string::npos) << live.out;
  EXPECT_NE(live.out.find("updates: 0 days applied, 1 skipped; " + map.string() + " unchanged"), std::string::npos)
      << live.out;
  const auto events = Events(JsonLines(json));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0]["skipped"], true);
  EXPECT_EQ(events[0]["saved"], false);
  EXPECT_EQ(TreeBytes(map), before);
}

TEST_F(LiveUpdateCli, NoObservationsLeaveTheMapByteIdentical) {
  const fs::path run = dir_->path() / "nothing";
  const fs::path map = FreshMap(run);
  const auto before = TreeBytes(map);

  // A camera over a missing rawlog delivers nothing: exit 1, nothing saved.
  const fs::path json = run / "out.jsonl";
  auto r = EvermapWithoutLeakCheck(Line(LiveArgv(Ini(run, run / "no_such.rawlog", 50), map, MapIni(), json)));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("no sensor delivered any observation"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("updates: 0 days applied, 0 skipped; " + map.string() + " unchanged"), std::string::npos)
      << r.out;
  EXPECT_EQ(TreeBytes(map), before);

  // Observations, but no panorama of the label: exit 0, nothing saved.
  std::vector<std::string> argv = LiveArgv(Ini(run, Shipped("route_day2.rawlog"), 50), map, MapIni(), json);
  argv.insert(argv.end(), {"--label", "NOT_PANO"});
  r = EvermapWithoutLeakCheck(Line(argv));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 / 0 panoramas localised"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("updates: 0 days applied, 0 skipped; " + map.string() + " unchanged"), std::string::npos)
      << r.out;
  EXPECT_TRUE(JsonLines(json).empty());
  EXPECT_EQ(TreeBytes(map), before);
}

TEST_F(LiveUpdateCli, ASecondWriterIsRefusedDuringALiveRun) {
  const fs::path run = dir_->path() / "locked";
  const fs::path map = FreshMap(run);
  const fs::path json = run / "out.jsonl";
  EvermapProcess p(LiveArgv(Ini(run, TwoDays(), 4), map, MapIni(), json), run / "out.txt", run / "err.txt");
  for (int i = 0; i < 600 && p.Running() && CountLines(json) < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
  const std::string holder = " is locked by PID " + std::to_string(p.pid()) + " since ";
  const auto update = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map.string()) + " --rawlog " +
                                              ShellQuote(Shipped("route_day2.rawlog")) + " --ini " +
                                              ShellQuote(MapIni()));
  EXPECT_EQ(update.exit_code, 1) << update.out << update.err;
  EXPECT_NE(update.err.find(map.string() + holder), std::string::npos) << update.err;
  EXPECT_NE(update.err.find("give --wait to wait for it"), std::string::npos) << update.err;
  // A second live update of the same map is refused before it starts a sensor.
  const fs::path other = run / "other";
  fs::create_directories(other);
  const auto second = EvermapWithoutLeakCheck(Line(LiveArgv(Ini(other, TwoDays(), 4), map, MapIni(), other / "o.jsonl")));
  EXPECT_EQ(second.exit_code, 1) << second.out << second.err;
  EXPECT_NE(second.err.find(map.string() + holder), std::string::npos) << second.err;
  EXPECT_TRUE(RawlogsIn(other).empty());
  ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
  p.Signal(SIGTERM);
  EXPECT_EQ(p.Wait(), 143) << p.Out() << p.Err();
  EXPECT_NO_THROW(map::LoadBundle(map.string()));
}

TEST_F(LiveUpdateCli, SigtermLeavesALoadableMapAndAValidRawlog) {
  // After a few panoramas of day 2, at the boundary (the 40th panorama
  // applies day 2's update) and into day 29 (the short variant: at the
  // boundary only). Every panorama localised belongs to a day the saved map
  // has applied; nothing else is applied.
  const std::vector<size_t> moments =
      ShortTestScale() ? std::vector<size_t>{39} : std::vector<size_t>{3, 39, 44};
  int round = 0;
  for (const size_t after_lines : moments) {
    SCOPED_TRACE("SIGTERM after " + std::to_string(after_lines) + " JSON lines");
    const fs::path run = dir_->path() / ("sigterm" + std::to_string(round++));
    const fs::path map = FreshMap(run);
    const fs::path json = run / "out.jsonl";
    EvermapProcess p(LiveArgv(Ini(run, TwoDays(), 8), map, MapIni(), json), run / "out.txt", run / "err.txt");
    for (int i = 0; i < 1200 && p.Running() && CountLines(json) < after_lines; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(p.Running()) << "exit " << p.Wait() << "\n" << p.Out() << p.Err();
    p.Signal(SIGTERM);
    EXPECT_EQ(p.Wait(), 143) << p.Out() << p.Err();
    EXPECT_NE(p.Err().find("terminated (SIGTERM)"), std::string::npos) << p.Err();

    std::set<int64_t> seen;
    std::set<int64_t> updated;
    size_t panoramas = 0;
    for (const auto& j : JsonLines(json)) {
      if (j.contains("event")) {
        EXPECT_EQ(j["saved"], true);
        updated.insert(j["day"].get<int64_t>());
      } else {
        ++panoramas;
        seen.insert(map::DayNumber(ParseIsoUtc(j["stamp"].get<std::string>()), 4.0));
      }
    }
    EXPECT_GE(seen.size(), 1u);
    EXPECT_EQ(updated, seen);
    std::vector<int64_t> applied;
    ASSERT_NO_THROW(applied = AppliedDays(map));
    EXPECT_EQ(std::set<int64_t>(applied.begin(), applied.end()), seen);
    EXPECT_NE(p.Out().find("saved " + map.string()), std::string::npos) << p.Out();

    const auto recorded = RawlogsIn(run);
    ASSERT_EQ(recorded.size(), 1u);
    const auto info = Evermap("rawlog info --json " + ShellQuote(recorded[0].string()));
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ij = nlohmann::json::parse(info.out);
    EXPECT_EQ(ij["status"], "clean") << info.out;
    // Everything localised was recorded (and more, when localisation lags
    // behind the camera).
    EXPECT_GE(ij["entries"].get<size_t>(), panoramas);
    EXPECT_LE(ij["entries"].get<size_t>(), 78u);
  }
}

TEST_F(LiveUpdateCli, ShippedReplayIniUpdatesTheMap) {
  // ini/live_replay.ini replays ./rawlogs/route_day2.rawlog and records to
  // ./evermap_replay_<date>.rawlog: run it from a directory where ./rawlogs
  // is the shipped folder.
  const fs::path run = dir_->path() / "shipped";
  const fs::path map = FreshMap(run);
  fs::create_directory_symlink(SourceDir() / "rawlogs", run / "rawlogs");
  const auto r = RunCommand("cd " + ShellQuote(run.string()) + " && LSAN_OPTIONS=detect_leaks=0 " +
                            ShellQuote(EvermapBinary()) + " live --ini " +
                            ShellQuote((SourceDir() / "ini/live_replay.ini").string()) + " --map office.evmap" +
                            " --map-ini " + ShellQuote(MapIni()) + " --mode update");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("39 / 39 panoramas localised"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("update day 2 (39 panoramas): 39 localised, 10 nodes updated"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("updates: 1 day applied, 0 skipped; office.evmap saved 1 time"), std::string::npos) << r.out;
  EXPECT_EQ(AppliedDays(map).size(), 1u);
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0].filename().string().rfind("evermap_replay_", 0), 0u);
}

}  // namespace
}  // namespace evermap::testing
