// `evermap navigate --live` end to end (issue 17, item 4): the simulator's
// robot base (plugins/sim_base, libevermap_sim_base.so) loaded as a robot
// plugin drives the simulated office's robot, whose panoramas stream from
// the simulator's driver (CEvermapSimSensor, scenario = robot) through a
// rawlog-grabber INI, in real time. A map taught from the shipped teach run;
// the short route 0..2 driven to arrival, checked against the ground truth
// the driver recorded; SIGTERM mid-route stops robot and sensors with a
// valid recording; and the errors a user meets first.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "live_fixtures.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/map_bundle.h"
#include "process.h"
#include "sim_keyframes.h"
#include "taught_map.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::string SimBasePlugin() { return (BinaryDir() / "lib" / "libevermap_sim_base.so").string(); }

class NavigateLiveCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = (dir_->path() / "office.evmap").string();
    nodes_ = new std::map<int, Pose2D>;
    BuildTeachMap(map_, "", *nodes_);
  }
  static void TearDownTestSuite() {
    delete nodes_;
    delete dir_;
  }

  // The sensors (live.ini) and the robot base (robot.ini) of one shared
  // simulation in real time, the robot starting at the route's start
  // (node 0's taught pose).
  static std::pair<fs::path, fs::path> WriteInis(const fs::path& dir, const std::string& name) {
    fs::create_directories(dir);
    const std::string world = (SourceDir() / "ini/worlds/office.ini").string();
    // Real time; half of it in the sanitizer pass (EVERMAP_TEST_SCALE=short),
    // whose slower panorama processing would otherwise cost control steps.
    const std::string simulation = "simulation = " + name + "\nworld = " + world +
                                   "\nstart = 2026-11-03T10:00\ntime_factor = " +
                                   (ShortTestScale() ? "0.5" : "1") + "\n";
    const fs::path live = dir / "live.ini";
    std::ofstream(live) << "[global]\nrawlog_prefix = " << (dir / "nav").string()
                        << "\ntime_between_launches = 0\n\n[SIM]\ndriver = CEvermapSimSensor\nprocess_rate = 20\n"
                        << simulation << "scenario = robot\nsensors = panorama,odometry\nground_truth = true\n"
                        << "panorama_period_s = 0.5\nodometry_period_s = 0.1\n";
    const fs::path robot = dir / "robot.ini";
    std::ofstream(robot) << "[robot]\n" << simulation << "start_pose = route\nseed = 1\n";
    return {live, robot};
  }

  static std::vector<std::string> NavigateArgs(const fs::path& live, const fs::path& robot, const std::string& route) {
    return {"navigate",     "--map",        map_,
            "--route",      route,          "--live",
            live.string(),  "--robot-plugin", SimBasePlugin(),
            "--robot-ini",  robot.string(), "--navigation-ini",
            (SourceDir() / "ini/navigation.ini").string(), "--json"};
  }

  static std::string Shell(const std::vector<std::string>& args) {
    std::string s;
    for (const std::string& a : args) s += (s.empty() ? "" : " ") + ShellQuote(a);
    return s;
  }

  static TempDir* dir_;
  static std::string map_;
  static std::map<int, Pose2D>* nodes_;
};
TempDir* NavigateLiveCli::dir_ = nullptr;
std::string NavigateLiveCli::map_;
std::map<int, Pose2D>* NavigateLiveCli::nodes_ = nullptr;

TEST_F(NavigateLiveCli, SimulatedBaseDrivesAShortRouteToArrival) {
  ASSERT_TRUE(fs::exists(SimBasePlugin())) << SimBasePlugin();
  const fs::path run = dir_->path() / "arrive";
  const auto [live, robot] = WriteInis(run, "arrive");
  const fs::path csv = run / "traj.csv";
  std::vector<std::string> args = NavigateArgs(live, robot, "0..2");
  args.insert(args.end(), {"--csv", csv.string()});
  const auto r = EvermapWithoutLeakCheck(Shell(args));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["outcome"], "arrived") << j["reason"];
  EXPECT_TRUE(j["arrived"].get<bool>());
  EXPECT_EQ(j["nodes_reached"], 3);
  EXPECT_EQ(j["route"], "0..2");
  EXPECT_EQ(j["robot_plugin"], SimBasePlugin());
  // Two ~2 m edges by the robot's odometry.
  EXPECT_GT(j["length_m"].get<double>(), 3.0);
  EXPECT_LT(j["length_m"].get<double>(), 6.0);
  // Panoramas every 0.5 s of the ~20 s (simulated) run.
  EXPECT_GE(j["panoramas_used"].get<int>(), 10);
  EXPECT_LE(j["panoramas_used"].get<int>(), j["panoramas_received"].get<int>());
  EXPECT_GT(j["lag_max_ms"].get<double>(), 0.0);
  for (const auto& n : j["nodes"]) EXPECT_TRUE(n["reached"].get<bool>()) << n;
  std::printf("navigate --live: %.1f s, %d steps at %.2f Hz (target %.2f), %d overruns, step max %.0f ms, lag mean "
              "%.0f ms max %.0f ms\n",
              j["duration_s"].get<double>(), j["control"]["steps"].get<int>(), j["control"]["rate_hz"].get<double>(),
              1.0 / j["control"]["period_s"].get<double>(), j["control"]["overruns"].get<int>(),
              j["control"]["max_step_ms"].get<double>(), j["lag_mean_ms"].get<double>(),
              j["lag_max_ms"].get<double>());

  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "wall_s,time_s,odo_x,odo_y,odo_yaw_deg,speed_mps,state,nodes_reached,avoiding,stale,step_ms");

  // The sensors' recording: a clean rawlog whose ground truth has the robot
  // stopped at node 2's taught position.
  const std::vector<fs::path> recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  EXPECT_EQ(j["recording"], recorded[0].string());
  const auto info = Evermap("rawlog info --json " + ShellQuote(recorded[0].string()));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["status"], "clean") << info.out;
  const map::testing::SimRun driven = map::testing::ReadSimRawlog(recorded[0].string());
  ASSERT_FALSE(driven.truth.empty());
  const Pose2D end = driven.truth.back();
  const Pose2D goal = nodes_->at(2);
  EXPECT_LT(std::hypot(end.x - goal.x, end.y - goal.y), 0.5)
      << "ended at " << end.x << "," << end.y << ", node 2 at " << goal.x << "," << goal.y;
}

TEST_F(NavigateLiveCli, SigtermStopsRobotAndSensorsWithAValidRecording) {
  ASSERT_TRUE(fs::exists(SimBasePlugin())) << SimBasePlugin();
  const fs::path run = dir_->path() / "sigterm";
  const auto [live, robot] = WriteInis(run, "sigterm");
  EvermapProcess p(NavigateArgs(live, robot, "0..9"), run / "out.txt", run / "err.txt");
  // Progress goes to stderr with --json: wait until the robot follows the route.
  for (int i = 0; i < 1200 && p.Running() && p.Err().find("following") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(p.Running()) << p.Out() << p.Err();
  p.Signal(SIGTERM);
  EXPECT_EQ(p.Wait(), 143) << p.Out() << p.Err();
  const auto j = nlohmann::json::parse(p.Out());
  EXPECT_EQ(j["outcome"], "interrupted");
  EXPECT_FALSE(j["arrived"].get<bool>());
  EXPECT_LT(j["nodes_reached"].get<int>(), 10);
  const std::vector<fs::path> recorded = RawlogsIn(run);
  ASSERT_EQ(recorded.size(), 1u);
  const auto info = Evermap("rawlog info --json " + ShellQuote(recorded[0].string()));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["status"], "clean") << info.out;
}

TEST_F(NavigateLiveCli, UsageAndPluginErrorsAreClear) {
  const fs::path run = dir_->path() / "errors";
  const auto [live, robot] = WriteInis(run, "errors");
  const std::string base = "navigate --map " + ShellQuote(map_) + " --live " + ShellQuote(live.string());

  auto r = Evermap(base);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--robot-plugin (with --live) is required"), std::string::npos) << r.err;
  r = Evermap(base + " --robot-plugin x.so --start 2026-11-03T10:00");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("excludes --live"), std::string::npos) << r.err;
  r = Evermap("navigate --map " + ShellQuote(map_) + " --start 2026-11-03T10:00 --robot-plugin x.so");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--robot-plugin requires --live"), std::string::npos) << r.err;

  const std::string missing = (run / "libmissing.so").string();
  r = Evermap(base + " --robot-plugin " + ShellQuote(missing));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("robot plugin " + missing + ": no such file"), std::string::npos) << r.err;

  // The shipped skeleton with link = serial: its own message, through evermap.
  const fs::path serial = run / "base.ini";
  std::ofstream(serial) << "[base]\nlink = serial\ndevice = /dev/ttyS9\n";
  r = Evermap(base + " --robot-plugin " + ShellQuote((BinaryDir() / "examples/robot_plugin/libmy_robot_base.so").string()) +
              " --robot-ini " + ShellQuote(serial.string()) + " --robot-section base");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create the robot from [base] of " + serial.string() +
                       ": link = serial on /dev/ttyS9: not written yet"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(RawlogsIn(run).empty()) << "nothing recorded before the robot exists";
}

}  // namespace
}  // namespace evermap::testing
