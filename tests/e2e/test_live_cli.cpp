// `evermap live` end to end without hardware: MRPT's CCameraSensor with
// grabber_type = image_dir over panoramas this test renders with the
// simulator at the true poses of the map's nodes (turned by 40 degrees),
// localised against a map built from the shipped teach rawlog; the
// recording, named as rawlog-grabber names it, read back by `rawlog info`.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include "cli.h"
#include "live_fixtures.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_bundle.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "process.h"
#include "sim_keyframes.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kTurnRad = 40.0 * 3.14159265358979323846 / 180.0;

class LiveCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = (dir_->path() / "office.evmap").string();
    const auto build = EvermapWithoutLeakCheck(
        "map build --rawlog " + ShellQuote((SourceDir() / "rawlogs/teach.rawlog").string()) + " --ini " +
        ShellQuote((SourceDir() / "ini/map.ini").string()) + " -o " + ShellQuote(map_));
    ASSERT_EQ(build.exit_code, 0) << build.err;

    // One panorama per node, rendered where the teach run took the node's
    // panorama (ground truth of the shipped rawlog), turned by kTurnRad.
    const map::HybridMap hybrid = map::LoadBundle(map_);
    const map::testing::SimRun teach = map::testing::ReadSimRawlog((SourceDir() / "rawlogs/teach.rawlog").string());
    const sim::World world = sim::World::Load((SourceDir() / "ini/worlds/office.ini").string());
    const sim::Scene scene = world.SceneAt(hybrid.nodes.begin()->second.created);
    sim::Renderer renderer(scene);
    const vision::EquirectCamera camera = map::testing::SimCamera();
    fs::create_directories(dir_->path() / "panoramas");
    expected_ = new std::vector<int>;
    for (const auto& [id, node] : hybrid.nodes) {
      size_t k = 0;
      while (k < teach.keyframes.size() && teach.keyframes[k].stamp != node.created) ++k;
      ASSERT_LT(k, teach.keyframes.size()) << "no teach panorama for node " << id;
      const Pose2D& p = teach.truth[k];
      const cv::Mat image = renderer.RenderPanorama(
          sim::MountPose(Eigen::Vector3d(p.x, p.y, p.yaw + kTurnRad), 0.0, sim::PanoramaOptions{}.mount_height_m),
          camera);
      char name[32];
      std::snprintf(name, sizeof name, "pano_%04zu.png", expected_->size());
      ASSERT_TRUE(cv::imwrite((dir_->path() / "panoramas" / name).string(), image));
      expected_->push_back(static_cast<int>(id));
    }
  }
  static void TearDownTestSuite() {
    delete expected_;
    delete dir_;
  }

  // A grabber INI with one image_dir camera over the rendered panoramas.
  static fs::path WriteIni(const fs::path& dir, int end_index, const std::string& extra = "") {
    fs::create_directories(dir);
    const fs::path ini = dir / "live.ini";
    std::ofstream(ini) << "[global]\nrawlog_prefix = " << (dir / "office").string()
                       << "\ntime_between_launches = 0\nrawlog_GZ_compress_level = 1\n\n"
                       << "[PANO_CAMERA]\ndriver = CCameraSensor\nprocess_rate = 2\nsensorLabel = PANO\n"
                       << "grabber_type = image_dir\nimage_dir_url = " << (dir_->path() / "panoramas").string()
                       << "\nleft_format = pano_%04d.png\nstart_index = 0\nend_index = " << end_index << "\n"
                       << extra;
    return ini;
  }

  static std::string LiveArgs(const fs::path& ini) {
    return "live --ini " + ShellQuote(ini.string()) + " --map " + ShellQuote(map_) + " --map-ini " +
           ShellQuote((SourceDir() / "ini/map.ini").string());
  }

  static TempDir* dir_;
  static std::string map_;
  static std::vector<int>* expected_;
};
TempDir* LiveCli::dir_ = nullptr;
std::string LiveCli::map_;
std::vector<int>* LiveCli::expected_ = nullptr;

TEST_F(LiveCli, EveryPanoramaLocalisedToItsNodeAndRecorded) {
  ASSERT_NE(expected_, nullptr);
  const int n = static_cast<int>(expected_->size());
  ASSERT_EQ(n, 10);
  const fs::path run = dir_->path() / "run";
  const fs::path ini = WriteIni(run, n - 1);
  const fs::path lines = run / "results.jsonl";
  const auto r = EvermapWithoutLeakCheck(LiveArgs(ini) + " --json-lines " + ShellQuote(lines.string()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(std::to_string(n) + " / " + std::to_string(n) + " panoramas localised"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Reached end index."), std::string::npos) << r.out;

  const auto results = JsonLines(lines);
  ASSERT_EQ(results.size(), static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("panorama " + std::to_string(i));
    const auto& j = results[i];
    ASSERT_FALSE(j["best_node"].is_null());
    EXPECT_EQ(j["best_node"].get<int>(), (*expected_)[i]);
    EXPECT_GT(j["similarity"].get<int>(), 0);
    ASSERT_FALSE(j["yaw_deg"].is_null());
    EXPECT_NEAR(std::abs(j["yaw_deg"].get<double>()), 40.0, 5.0);
    EXPECT_GE(j["lag_ms"].get<double>(), 0.0);
    EXPECT_TRUE(j["stamp"].is_string());
    if (i > 0) {
      EXPECT_GT(j["stamp"].get<std::string>(), results[i - 1]["stamp"].get<std::string>());
    }
  }

  // The recording: <prefix>_<date>.rawlog with the images beside it.
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0].filename().string().rfind("office_", 0), 0u);
  const fs::path images = run / (recorded[0].stem().string() + "_Images");
  ASSERT_TRUE(fs::is_directory(images));
  EXPECT_EQ(std::distance(fs::directory_iterator(images), fs::directory_iterator()), n);
  const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto ij = nlohmann::json::parse(info.out);
  EXPECT_EQ(ij["status"], "clean") << info.out;
  EXPECT_EQ(ij["entries"].get<int>(), n) << info.out;
  ASSERT_EQ(ij["sensors"].size(), 1u) << info.out;
  EXPECT_EQ(ij["sensors"][0]["label"], "PANO");
  EXPECT_EQ(ij["sensors"][0]["count"].get<int>(), n);
  EXPECT_EQ(ij["sensors"][0]["external_images"].get<int>(), n);
}

TEST_F(LiveCli, RawlogCameraGivesTheResultsOfOfflineLocalise) {
  // CCameraSensor's grabber_type = rawlog replays the PANO images of a
  // shipped rawlog with their stamps: live gives what `evermap localise`
  // gives for the same rawlog, image by image.
  const fs::path run = dir_->path() / "rawlog_camera";
  fs::create_directories(run);
  const std::string day2 = (SourceDir() / "rawlogs/route_day2.rawlog").string();
  const fs::path ini = run / "live.ini";
  std::ofstream(ini) << "[global]\nrawlog_prefix = " << (run / "day2").string()
                     << "\ntime_between_launches = 0\n\n[PANO_CAMERA]\ndriver = CCameraSensor\nprocess_rate = 10\n"
                     << "sensorLabel = PANO\ngrabber_type = rawlog\nrawlog_file = " << day2
                     << "\nrawlog_camera_sensor_label = PANO\n";
  const fs::path lines = run / "results.jsonl";
  const auto live = EvermapWithoutLeakCheck(LiveArgs(ini) + " --json-lines " + ShellQuote(lines.string()));
  ASSERT_EQ(live.exit_code, 0) << live.out << live.err;
  const auto offline = EvermapWithoutLeakCheck("localise --map " + ShellQuote(map_) + " --rawlog " +
                                               ShellQuote(day2) + " --ini " +
                                               ShellQuote((SourceDir() / "ini/map.ini").string()) + " --json");
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  const auto expected = nlohmann::json::parse(offline.out)["results"];
  const auto results = JsonLines(lines);
  ASSERT_EQ(results.size(), expected.size());
  ASSERT_EQ(results.size(), 39u);
  for (size_t i = 0; i < results.size(); ++i) {
    SCOPED_TRACE("panorama " + std::to_string(i));
    EXPECT_EQ(results[i]["stamp"], expected[i]["time"]);
    EXPECT_EQ(results[i]["best_node"], expected[i]["best_node"]);
    EXPECT_EQ(results[i]["similarity"], expected[i]["similarity"]);
  }
  const auto recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["entries"].get<int>(), 39);
}

TEST_F(LiveCli, SignalsStopCleanlyWithAValidRecording) {
  for (const auto& [signo, code, text] : {std::tuple{SIGTERM, 143, "terminated (SIGTERM)"},
                                          std::tuple{SIGINT, 130, "interrupted (SIGINT)"}}) {
    SCOPED_TRACE(text);
    const fs::path run = dir_->path() / ("signal" + std::to_string(signo));
    // Ten frames at 2 Hz take 5 s; the signal comes after the second result.
    const fs::path ini = WriteIni(run, 9);
    const fs::path lines = run / "results.jsonl";
    EvermapProcess p({"live", "--ini", ini.string(), "--map", map_, "--map-ini",
                      (SourceDir() / "ini/map.ini").string(), "--json-lines", lines.string()},
                     run / "out.txt", run / "err.txt");
    for (int i = 0; i < 600 && p.Running() && CountLines(lines) < 2; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
    p.Signal(signo);
    EXPECT_EQ(p.Wait(), code) << p.Out() << p.Err();
    EXPECT_NE(p.Err().find(text), std::string::npos) << p.Err();
    EXPECT_NE(p.Out().find("recorded "), std::string::npos) << p.Out();
    const auto recorded = RawlogsIn(run);
    ASSERT_EQ(recorded.size(), 1u);
    const auto info = Evermap("rawlog info " + ShellQuote(recorded[0].string()) + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ij = nlohmann::json::parse(info.out);
    EXPECT_EQ(ij["status"], "clean") << info.out;
    EXPECT_GE(ij["entries"].get<int>(), 2);
    EXPECT_LT(ij["entries"].get<int>(), 10);
    EXPECT_GE(JsonLines(lines).size(), 2u);
  }
}

TEST_F(LiveCli, UnknownDriverAndUnknownKeyAreClearErrors) {
  const fs::path run = dir_->path() / "errors";
  fs::create_directories(run);
  const fs::path bad_driver = run / "driver.ini";
  std::ofstream(bad_driver) << "[global]\nrawlog_prefix = " << (run / "x").string()
                            << "\n[LASER]\ndriver = CHokuyoURGG\nprocess_rate = 10\n";
  auto r = EvermapWithoutLeakCheck(LiveArgs(bad_driver));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[LASER] driver = \"CHokuyoURGG\": no such mrpt::hwdrivers class (did you mean CHokuyoURG?)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("registered classes: "), std::string::npos) << r.err;

  const fs::path bad_key = WriteIni(run / "key", 9, "left_filename_format = pano_%04d.png\n");
  r = EvermapWithoutLeakCheck(LiveArgs(bad_key));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("[PANO_CAMERA] left_filename_format: not a key of driver CCameraSensor"), std::string::npos)
      << r.err;
  EXPECT_TRUE(RawlogsIn(run / "key").empty());  // nothing recorded for a bad configuration

  // A camera over a missing folder delivers nothing: exit 1, no empty rawlog.
  const fs::path missing = WriteIni(run / "missing", 9);
  std::string text;
  {
    std::ifstream in(missing);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string url = "image_dir_url = " + (dir_->path() / "panoramas").string();
  text.replace(text.find(url), url.size(), "image_dir_url = " + (run / "no_such_folder").string());
  std::ofstream(missing) << text;
  r = EvermapWithoutLeakCheck(LiveArgs(missing));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("no sensor delivered any observation (nothing recorded); [PANO_CAMERA]: Error reading "
                       "images from directory"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(RawlogsIn(run / "missing").empty());

  r = EvermapWithoutLeakCheck(LiveArgs(WriteIni(run / "mode", 9)) + " --mode dance");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(LiveCli, ShippedExampleIniRuns) {
  // ini/live_camera_dir.ini reads ./panoramas/pano_%04d.png and records to
  // ./evermap_live_<date>.rawlog: run it from a directory holding the
  // panoramas, with --record putting the recording into ./recordings/.
  const fs::path run = dir_->path() / "shipped";
  fs::create_directories(run);
  fs::create_directory_symlink(dir_->path() / "panoramas", run / "panoramas");
  const auto r = RunCommand("cd " + ShellQuote(run.string()) + " && LSAN_OPTIONS=detect_leaks=0 " +
                            ShellQuote(EvermapBinary()) + " " + LiveArgs(SourceDir() / "ini/live_camera_dir.ini") +
                            " --record recordings");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("10 / 10 panoramas localised"), std::string::npos) << r.out;
  EXPECT_TRUE(RawlogsIn(run).empty());  // --record moves it from rawlog_prefix's folder
  const auto recorded = RawlogsIn(run / "recordings");
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(recorded[0].filename().string().rfind("evermap_live_", 0), 0u);
}

}  // namespace
}  // namespace evermap::testing
