// `--live INI` as the input of the pipeline commands (app/source_arg.h), end
// to end without hardware: MRPT's CCameraSensor with grabber_type = rawlog
// replays the panoramas of a small rawlog this test writes (the first
// panoramas of the shipped day-2 route), so `localise --live` and `map
// update --live` must give exactly what `--rawlog` gives for that rawlog.
// The recording (images stored externally, as CCameraSensor does) read
// back by `localise --rawlog` checks that offline readers find external
// images. Usage errors, a bad INI, and SIGINT/SIGTERM ending the input.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationImage.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>

#include "cli.h"
#include "evermap/io/rawlog_reader.h"
#include "evermap/io/rawlog_writer.h"
#include "live_fixtures.h"
#include "process.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kPanoramas = 8;

std::string MapIni() { return (SourceDir() / "ini/map.ini").string(); }

size_t FilesIn(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

class LiveInputsCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new TempDir; }
  static void TearDownTestSuite() { delete dir_; }

  // The map and the rawlog, made by the first test (in SetUp, so that a
  // failure fails the tests instead of skipping them).
  void SetUp() override {
    static bool ready = false;
    if (!ready) {
      Prepare();
      ready = !HasFatalFailure();
    }
    ASSERT_TRUE(ready) << "the map or the rawlog of the suite could not be made";
  }

  static void Prepare() {
    map_ = (dir_->path() / "office.evmap").string();
    const auto build = EvermapWithoutLeakCheck("map build --rawlog " +
                                               ShellQuote((SourceDir() / "rawlogs/teach.rawlog").string()) +
                                               " --ini " + ShellQuote(MapIni()) + " -o " + ShellQuote(map_));
    ASSERT_EQ(build.exit_code, 0) << build.err;

    // The first kPanoramas panoramas of day 2, images embedded.
    day_ = (dir_->path() / "day.rawlog").string();
    io::RawlogWriter writer(day_);
    int written = 0;
    io::ReadObservations((SourceDir() / "rawlogs/route_day2.rawlog").string(), io::RawlogScanOptions{},
                         [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
                           if (written == kPanoramas || obs->sensorLabel != "PANO") return;
                           if (!std::dynamic_pointer_cast<mrpt::obs::CObservationImage>(obs)) return;
                           writer.Write(*obs);
                           ++written;
                         });
    writer.Commit();
    ASSERT_EQ(written, kPanoramas);
  }

  // A grabber INI replaying day_ at `rate_hz`, recording to <run>/day_<date>.rawlog.
  static fs::path Ini(const fs::path& run, double rate_hz = 20) {
    return WriteTextFile(run / "live.ini",
                         GrabberGlobal(run / "day") + RawlogCameraSection("PANO_CAMERA", day_, "PANO", rate_hz));
  }

  static CommandResult Localise(const std::string& input) {
    return EvermapWithoutLeakCheck("localise --map " + ShellQuote(map_) + " " + input + " --ini " +
                                   ShellQuote(MapIni()) + " --json");
  }

  static TempDir* dir_;
  static std::string map_;
  static std::string day_;
};
TempDir* LiveInputsCli::dir_ = nullptr;
std::string LiveInputsCli::map_;
std::string LiveInputsCli::day_;

void ExpectSameLocalisation(const nlohmann::json& results, const nlohmann::json& expected) {
  ASSERT_EQ(results.size(), expected.size());
  for (size_t i = 0; i < results.size(); ++i) {
    SCOPED_TRACE("panorama " + std::to_string(i));
    EXPECT_EQ(results[i]["time"], expected[i]["time"]);
    EXPECT_EQ(results[i]["best_node"], expected[i]["best_node"]);
    EXPECT_EQ(results[i]["similarity"], expected[i]["similarity"]);
    EXPECT_EQ(results[i]["runner_up"], expected[i]["runner_up"]);
    EXPECT_EQ(results[i]["yaw_deg"], expected[i]["yaw_deg"]);
  }
}

TEST_F(LiveInputsCli, LocaliseLiveGivesTheResultsOfLocaliseRawlog) {
  const auto offline = Localise("--rawlog " + ShellQuote(day_));
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  const auto expected = nlohmann::json::parse(offline.out);
  ASSERT_EQ(expected["panoramas"].get<int>(), kPanoramas);
  EXPECT_GE(expected["localised"].get<int>(), kPanoramas - 1);

  const fs::path run = dir_->path() / "localise";
  const fs::path ini = Ini(run);
  const auto live = Localise("--live " + ShellQuote(ini.string()) + " --record " + ShellQuote((run / "rec").string()));
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  const auto j = nlohmann::json::parse(live.out);
  EXPECT_EQ(j["live"], ini.string());
  EXPECT_EQ(j["panoramas"], expected["panoramas"]);
  EXPECT_EQ(j["localised"], expected["localised"]);
  ExpectSameLocalisation(j["results"], expected["results"]);

  // The recording went to --record, named as rawlog-grabber names it, with
  // CCameraSensor's external images beside it; the JSON names it.
  EXPECT_TRUE(RawlogsIn(run).empty());
  const auto recorded = RawlogsIn(run / "rec");
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(j["rawlog"], recorded[0].string());
  EXPECT_EQ(recorded[0].filename().string().rfind("day_", 0), 0u);
  EXPECT_EQ(FilesIn(run / "rec" / (recorded[0].stem().string() + "_Images")), static_cast<size_t>(kPanoramas));

  // Read back offline from another directory: the external images are found
  // beside the rawlog, and give the same results.
  const auto again = RunCommand("cd / && LSAN_OPTIONS=detect_leaks=0 " + ShellQuote(EvermapBinary()) +
                                " localise --map " + ShellQuote(map_) + " --rawlog " +
                                ShellQuote(recorded[0].string()) + " --ini " + ShellQuote(MapIni()) + " --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  ExpectSameLocalisation(nlohmann::json::parse(again.out)["results"], expected["results"]);
}

TEST_F(LiveInputsCli, MapUpdateLiveAppliesTheDayAsTheRawlogDoes) {
  const fs::path run = dir_->path() / "update";
  fs::create_directories(run);
  const fs::path offline_map = run / "offline.evmap";
  const fs::path live_map = run / "live.evmap";
  fs::copy(map_, offline_map, fs::copy_options::recursive);
  fs::copy(map_, live_map, fs::copy_options::recursive);

  const auto offline = EvermapWithoutLeakCheck("map update --map " + ShellQuote(offline_map.string()) +
                                               " --rawlog " + ShellQuote(day_) + " --ini " + ShellQuote(MapIni()) +
                                               " --json");
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  const auto expected = nlohmann::json::parse(offline.out);
  ASSERT_TRUE(expected["saved"].get<bool>()) << offline.out;

  const fs::path ini = Ini(run);
  const auto live = EvermapWithoutLeakCheck("map update --map " + ShellQuote(live_map.string()) + " --live " +
                                            ShellQuote(ini.string()) + " --ini " + ShellQuote(MapIni()) + " --json");
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  const auto j = nlohmann::json::parse(live.out);
  EXPECT_TRUE(j["saved"].get<bool>());
  EXPECT_EQ(j["live"], ini.string());
  EXPECT_EQ(j["panoramas"], expected["panoramas"]);
  EXPECT_EQ(j["days"], expected["days"]);
  ASSERT_EQ(RawlogsIn(run).size(), 1u);  // where [global] rawlog_prefix says
  EXPECT_EQ(j["rawlog"], RawlogsIn(run)[0].string());

  // The updated map loads, and localises as the offline-updated one does.
  const auto info = EvermapWithoutLeakCheck("map info --map " + ShellQuote(live_map.string()));
  EXPECT_EQ(info.exit_code, 0) << info.err;
  auto localise = [&](const fs::path& map) {
    return EvermapWithoutLeakCheck("localise --map " + ShellQuote(map.string()) + " --rawlog " + ShellQuote(day_) +
                                   " --ini " + ShellQuote(MapIni()) + " --mode adaptive --json");
  };
  const auto a = localise(offline_map);
  const auto b = localise(live_map);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["results"], nlohmann::json::parse(b.out)["results"]);
}

TEST_F(LiveInputsCli, ExactlyOneInputIsAUsageError) {
  const fs::path run = dir_->path() / "usage";
  const std::string ini = ShellQuote(Ini(run).string());
  const std::string rawlog = ShellQuote(day_);
  const std::string out = ShellQuote((run / "out").string());
  // Every command that reads a rawlog, with its other required options.
  for (const std::string& command :
       {std::string("map build -o ") + out, "map update --map " + ShellQuote(map_), "localise --map " + ShellQuote(map_),
        "temporal build --places " + ini + " -o " + out, "temporal localise --map " + out,
        "places build --places " + ini + " -o " + out, "places localise --map " + out}) {
    SCOPED_TRACE(command);
    auto r = Evermap(command + " --rawlog " + rawlog + " --live " + ini);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--rawlog excludes --live"), std::string::npos) << r.err;

    r = Evermap(command);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--rawlog FILE or --live INI is required"), std::string::npos) << r.err;

    r = Evermap(command + " --rawlog " + rawlog + " --record " + out);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--record requires --live"), std::string::npos) << r.err;

    const auto help = Evermap(command + " --help");
    EXPECT_EQ(help.exit_code, 0) << help.err;
    EXPECT_NE(help.out.find("--live INI"), std::string::npos) << help.out;
  }
  EXPECT_TRUE(RawlogsIn(run).empty());  // nothing ran
  EXPECT_FALSE(fs::exists(run / "out"));
}

TEST_F(LiveInputsCli, BadIniNamesTheFileAndSection) {
  const fs::path run = dir_->path() / "bad";
  const fs::path driver = WriteTextFile(run / "driver.ini", GrabberGlobal(run / "x") +
                                                                "[LASER]\ndriver = CHokuyoURGG\nprocess_rate = 10\n");
  auto r = Localise("--live " + ShellQuote(driver.string()));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find(driver.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[LASER] driver = \"CHokuyoURGG\": no such mrpt::hwdrivers class"), std::string::npos)
      << r.err;

  const fs::path key = WriteTextFile(run / "key.ini", GrabberGlobal(run / "y") +
                                                          RawlogCameraSection("CAM", day_, "PANO", 20) +
                                                          "rawlog_camera_label = PANO\n");
  r = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map_) + " --live " + ShellQuote(key.string()));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("[CAM] rawlog_camera_label: not a key of driver CCameraSensor"), std::string::npos) << r.err;

  r = Localise("--live " + ShellQuote((run / "missing.ini").string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find((run / "missing.ini").string()), std::string::npos) << r.err;
  EXPECT_TRUE(RawlogsIn(run).empty());

  // A sensor that delivers nothing: the message names the INI.
  const fs::path empty = WriteTextFile(run / "empty.ini",
                                       GrabberGlobal(run / "z") + RawlogCameraSection("CAM", day_, "NO_SUCH_LABEL", 20));
  r = EvermapWithoutLeakCheck("map build --live " + ShellQuote(empty.string()) + " -o " +
                              ShellQuote((run / "new.evmap").string()));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("live " + empty.string() + ": no panoramas labelled \"PANO\""), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(run / "new.evmap"));
}

TEST_F(LiveInputsCli, SignalEndsTheInputAndTheCommandFinishesWithWhatItReceived) {
  for (const auto& [signo, name] : {std::tuple{SIGINT, "SIGINT"}, std::tuple{SIGTERM, "SIGTERM"}}) {
    SCOPED_TRACE(name);
    const fs::path run = dir_->path() / (std::string("signal_") + name);
    const fs::path map = run / "office.evmap";
    fs::create_directories(run);
    fs::copy(map_, map, fs::copy_options::recursive);
    // kPanoramas at 2 Hz take 4 s; the signal comes once three images are
    // recorded (how many of them reached the update by then is not known:
    // the last ones may still wait in the reorder window).
    const fs::path ini = Ini(run, 2);
    EvermapProcess p({"map", "update", "--map", map.string(), "--live", ini.string(), "--ini", MapIni(), "--json"},
                     run / "out.txt", run / "err.txt");
    auto images = [&] {
      const auto recorded = RawlogsIn(run);
      return recorded.empty() ? size_t{0} : FilesIn(run / (recorded[0].stem().string() + "_Images"));
    };
    for (int i = 0; i < 600 && p.Running() && images() < 3; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
    p.Signal(signo);
    ASSERT_EQ(p.Wait(), 0) << p.Out() << p.Err();
    EXPECT_NE(p.Err().find(std::string("stopped by ") + name), std::string::npos) << p.Err();
    EXPECT_NE(p.Err().find("live " + ini.string()), std::string::npos) << p.Err();
    const auto j = nlohmann::json::parse(p.Out());
    const int used = j["panoramas"].get<int>();
    EXPECT_LT(used, kPanoramas);
    if (used > 0) {
      EXPECT_TRUE(j["saved"].get<bool>());
    }

    // The map is whole, and the recording is a clean rawlog with at least
    // what was used.
    EXPECT_EQ(EvermapWithoutLeakCheck("map info --map " + ShellQuote(map.string())).exit_code, 0);
    const auto recorded = RawlogsIn(run);
    ASSERT_EQ(recorded.size(), 1u);
    const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ij = nlohmann::json::parse(info.out);
    EXPECT_EQ(ij["status"], "clean");
    EXPECT_GE(ij["entries"].get<int>(), std::max(used, 3));
  }
}

}  // namespace
}  // namespace evermap::testing
