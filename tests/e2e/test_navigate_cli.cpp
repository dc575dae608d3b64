// `evermap navigate` and `evermap heading` end to end: a map taught from the
// shipped teach run, a short closed-loop run with every output (JSON, CSV,
// PNG, rawlog), the recorded run read back by `map update` and by `heading`,
// and the errors a user meets first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli.h"
#include "test_files.h"

namespace evermap::testing {
namespace {

std::string Shipped(const std::string& path) { return ShellQuote((SourceDir() / path).string()); }

class NavigateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = (dir_->path() / "office.evmap").string();
    const CommandResult build = EvermapWithoutLeakCheck("map build --quiet --rawlog " + Shipped("rawlogs/teach.rawlog") +
                                                        " -o " + ShellQuote(map_));
    ASSERT_EQ(build.exit_code, 0) << build.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string In(const std::string& name) { return (dir_->path() / name).string(); }
  static std::string Navigate(const std::string& args) {
    return "navigate --map " + ShellQuote(map_) + " --sim " + Shipped("ini/worlds/office.ini") + " --taught " +
           Shipped("rawlogs/teach.rawlog") + " --navigation-ini " + Shipped("ini/navigation.ini") + " " + args;
  }
  static TempDir* dir_;
  static std::string map_;
};
TempDir* NavigateCli::dir_ = nullptr;
std::string NavigateCli::map_;

TEST_F(NavigateCli, ShortRunWritesEveryOutputAndItsRawlogFeedsTheMap) {
  const CommandResult run = EvermapWithoutLeakCheck(
      Navigate("--route 0..3 --start 2026-11-03T10:00 --json --csv " + ShellQuote(In("traj.csv")) + " --png " +
               ShellQuote(In("run.png")) + " --record " + ShellQuote(In("run.rawlog"))));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  for (const char* key : {"reached_goal", "collisions", "avoidance_manoeuvres", "length_m", "bending_energy",
                          "lateral_mean_m", "lateral_max_m", "duration_s", "nodes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["reached_goal"].get<bool>());
  EXPECT_EQ(j["collisions"], 0);
  EXPECT_EQ(j["route"], "0..3");
  ASSERT_EQ(j["nodes"].size(), 4u);
  for (const auto& n : j["nodes"]) {
    EXPECT_TRUE(n["reached"].get<bool>());
    EXPECT_GT(n["similarity"].get<int>(), 30);
  }
  // Three 2 m edges.
  EXPECT_GT(j["length_m"].get<double>(), 5.0);
  EXPECT_LT(j["length_m"].get<double>(), 7.5);

  std::ifstream csv(In("traj.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,x,y,yaw_deg,odo_x,odo_y,odo_yaw_deg,avoiding");
  EXPECT_GT(std::filesystem::file_size(In("run.png")), 10000u);

  // The recorded run is a standard rawlog: the map update and `heading` read it.
  const CommandResult info = Evermap("rawlog info --json " + ShellQuote(In("run.rawlog")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const CommandResult update =
      EvermapWithoutLeakCheck("map update --quiet --map " + ShellQuote(map_) + " --rawlog " + ShellQuote(In("run.rawlog")));
  EXPECT_EQ(update.exit_code, 0) << update.err;
  const CommandResult heading = Evermap("heading --json --map " + ShellQuote(map_) + " --rawlog " +
                                        ShellQuote(In("run.rawlog")) + " --route 0..3 --csv " +
                                        ShellQuote(In("heading.csv")));
  ASSERT_EQ(heading.exit_code, 0) << heading.err;
  const auto h = nlohmann::json::parse(heading.out);
  EXPECT_EQ(h["state"], "arrived");
  EXPECT_EQ(h["nodes_reached"], 4);
  // Scored on the run's own odometry, it drove about what the simulator measured.
  EXPECT_NEAR(h["length_m"].get<double>(), j["length_m"].get<double>(), 0.5);
  EXPECT_GE(h["samples"].size(), 10u);
}

TEST_F(NavigateCli, BadInputIsAClearError) {
  const CommandResult route = Evermap(Navigate("--route 0..12 --start 2026-11-03T10:00"));
  EXPECT_EQ(route.exit_code, 2);
  EXPECT_NE(route.err.find("node 12 is not in the map"), std::string::npos) << route.err;
  const CommandResult pose = Evermap(Navigate("--start 2026-11-03T10:00 --start-pose 1,2"));
  EXPECT_EQ(pose.exit_code, 2);
  EXPECT_NE(pose.err.find("--start-pose"), std::string::npos) << pose.err;
  const CommandResult taught = Evermap("navigate --map " + ShellQuote(map_) + " --start 2026-11-03T10:00 --sim " +
                                       Shipped("ini/worlds/office.ini") + " --taught " + ShellQuote(In("missing.rawlog")));
  EXPECT_NE(taught.exit_code, 0);
  EXPECT_NE(taught.err.find("missing.rawlog"), std::string::npos) << taught.err;
  std::ofstream(In("bad.ini")) << "[navigation]\navoid = bug2\n";
  const CommandResult ini = Evermap("navigate --map " + ShellQuote(map_) + " --start 2026-11-03T10:00 --sim " +
                                    Shipped("ini/worlds/office.ini") + " --navigation-ini " + ShellQuote(In("bad.ini")));
  EXPECT_EQ(ini.exit_code, 1);
  EXPECT_NE(ini.err.find("avoid"), std::string::npos) << ini.err;
}

}  // namespace
}  // namespace evermap::testing
