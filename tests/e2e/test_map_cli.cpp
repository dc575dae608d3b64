// `evermap map build | update` and `evermap localise` end to end on the
// shipped simulator rawlogs, and their errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Shipped(const std::string& name) {
  return ShellQuote((SourceDir() / "rawlogs" / name).string());
}
std::string MapIni() { return ShellQuote((SourceDir() / "ini" / "map.ini").string()); }

class MapCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = (dir_->path() / "office.evmap").string();
    build_ = new CommandResult(EvermapWithoutLeakCheck("map build --rawlog " + Shipped("teach.rawlog") + " --ini " +
                                       MapIni() + " -o " + ShellQuote(map_) + " --json"));
  }
  static void TearDownTestSuite() {
    delete build_;
    delete dir_;
  }
  static TempDir* dir_;
  static std::string map_;
  static CommandResult* build_;
};
TempDir* MapCli::dir_ = nullptr;
std::string MapCli::map_;
CommandResult* MapCli::build_ = nullptr;

TEST_F(MapCli, BuildUpdateLocalise) {
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  const auto b = nlohmann::json::parse(build_->out);
  EXPECT_EQ(b["nodes"], 10);
  EXPECT_EQ(b["panoramas"], 68);
  EXPECT_EQ(b["edges"]["odometry"], 9);
  EXPECT_GE(b["edges"]["visual"].get<int>(), 1);
  EXPECT_TRUE(std::filesystem::is_directory(map_));

  // Day 2, then again (not counted twice), then day 29.
  const auto u = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map_) + " --rawlog " +
                         Shipped("route_day2.rawlog") + " --ini " + MapIni() + " --json");
  ASSERT_EQ(u.exit_code, 0) << u.err;
  const auto uj = nlohmann::json::parse(u.out);
  ASSERT_EQ(uj["days"].size(), 1u);
  EXPECT_EQ(uj["days"][0]["day_since_teach"], 2);
  EXPECT_FALSE(uj["days"][0]["skipped"].get<bool>());
  EXPECT_TRUE(uj["saved"].get<bool>());
  ASSERT_GE(uj["days"][0]["nodes"].size(), 9u);
  for (const auto& n : uj["days"][0]["nodes"]) {
    EXPECT_GE(n["matches"].get<int>(), 30);
    EXPECT_GT(n["added"].get<int>(), 0);  // the day's new features enter STM
    EXPECT_EQ(n["promoted"], 0);          // nothing can reach LTM on the first update
  }

  const auto again = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map_) + " --rawlog " +
                             Shipped("route_day2.rawlog") + " --ini " + MapIni());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("already applied, skipped (not counted again)"), std::string::npos)
      << again.out;
  EXPECT_NE(again.out.find("unchanged"), std::string::npos) << again.out;

  const auto u29 = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map_) + " --rawlog " +
                           Shipped("route_day29.rawlog") + " --ini " + MapIni());
  ASSERT_EQ(u29.exit_code, 0) << u29.err;
  EXPECT_NE(u29.out.find("day 29 (39 panoramas)"), std::string::npos) << u29.out;
  EXPECT_NE(u29.out.find("saved "), std::string::npos) << u29.out;

  const std::string csv = (dir_->path() / "loc.csv").string();
  for (const std::string& mode : {std::string("static"), std::string("adaptive")}) {
    const auto l = EvermapWithoutLeakCheck("localise --map " + ShellQuote(map_) + " --rawlog " +
                           Shipped("route_day29.rawlog") + " --ini " + MapIni() + " --mode " +
                           mode + " --csv " + ShellQuote(csv) + " --json");
    ASSERT_EQ(l.exit_code, 0) << l.err;
    const auto lj = nlohmann::json::parse(l.out);
    EXPECT_EQ(lj["mode"], mode);
    ASSERT_EQ(lj["results"].size(), 39u);
    EXPECT_GE(lj["localised"].get<int>(), 37);
    for (const auto& r : lj["results"]) {
      if (r["best_node"].is_null()) continue;
      EXPECT_GE(r["similarity"].get<int>(), r["runner_up_similarity"].get<int>());
      EXPECT_NE(r["best_node"], r["runner_up"]);
    }
    std::ifstream in(csv);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    EXPECT_EQ(text.rfind("time,best_node,similarity,runner_up,runner_up_similarity,yaw_deg\n", 0),
              0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 40);
  }
  // Text output: one line per panorama plus the summary.
  const auto text = EvermapWithoutLeakCheck("localise --map " + ShellQuote(map_) + " --rawlog " +
                            Shipped("route_day2.rawlog") + " --ini " + MapIni());
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("panoramas localised (adaptive views, 10 nodes)"), std::string::npos)
      << text.out;
}

TEST_F(MapCli, MissingRawlogNamesTheFile) {
  const std::string missing = (dir_->path() / "nope.rawlog").string();
  const auto r = EvermapWithoutLeakCheck("map build --rawlog " + ShellQuote(missing) + " -o " +
                         ShellQuote((dir_->path() / "x.evmap").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nope.rawlog"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_->path() / "x.evmap"));
}

TEST_F(MapCli, CorruptMapNamesTheFile) {
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  const std::filesystem::path bad = dir_->path() / "bad.evmap";
  std::filesystem::copy(map_, bad, std::filesystem::copy_options::recursive);
  std::ofstream(bad / "nodes.evmn", std::ios::binary | std::ios::trunc) << "garbage";
  const auto r = EvermapWithoutLeakCheck("localise --map " + ShellQuote(bad.string()) + " --rawlog " +
                         Shipped("route_day2.rawlog"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nodes.evmn"), std::string::npos) << r.err;
  const auto u = EvermapWithoutLeakCheck("map update --map " + ShellQuote(bad.string()) + " --rawlog " +
                         Shipped("route_day2.rawlog"));
  EXPECT_EQ(u.exit_code, 1);
  EXPECT_NE(u.err.find("nodes.evmn"), std::string::npos) << u.err;
}

TEST_F(MapCli, BadIniKeyNamesTheKey) {
  const std::string ini = (dir_->path() / "bad.ini").string();
  std::ofstream(ini) << "[map_teach]\nnode_spacing = 2\n";
  const auto r =
      EvermapWithoutLeakCheck("map build --rawlog " + Shipped("teach.rawlog") + " --ini " + ShellQuote(ini) +
              " -o " + ShellQuote((dir_->path() / "y.evmap").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("node_spacing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.ini"), std::string::npos) << r.err;
  std::ofstream(ini, std::ios::trunc) << "[map_update]\nday_boundary_h = 25\n";
  const auto u = EvermapWithoutLeakCheck("map update --map " + ShellQuote(map_) + " --rawlog " +
                         Shipped("route_day2.rawlog") + " --ini " + ShellQuote(ini));
  EXPECT_EQ(u.exit_code, 1);
  EXPECT_NE(u.err.find("day_boundary_h"), std::string::npos) << u.err;
}

TEST_F(MapCli, UsageErrorsExitTwo) {
  EXPECT_EQ(EvermapWithoutLeakCheck("map build --rawlog " + Shipped("teach.rawlog")).exit_code, 2);  // no -o
  EXPECT_EQ(EvermapWithoutLeakCheck("localise --map " + ShellQuote(map_) + " --rawlog " +
                    Shipped("route_day2.rawlog") + " --mode dynamic")
                .exit_code,
            2);
  EXPECT_EQ(EvermapWithoutLeakCheck("map").exit_code, 2);
  EXPECT_EQ(EvermapWithoutLeakCheck("map build --rawlog " + Shipped("teach.rawlog") + " --odometry wheels -o " +
                                    ShellQuote((dir_->path() / "w.evmap").string()))
                .exit_code,
            2);
}

// The odometry policy is the user's to choose: the shipped teach run carries
// CObservationOdometry only, so with --odometry actions no panorama has odometry.
TEST_F(MapCli, OdometryPolicyIsApplied) {
  const auto r = EvermapWithoutLeakCheck("map build --rawlog " + Shipped("teach.rawlog") +
                                         " --odometry actions -o " + ShellQuote((dir_->path() / "a.evmap").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no panoramas labelled \"PANO\" with odometry (68 panoramas"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_->path() / "a.evmap"));
}

}  // namespace
}  // namespace evermap::testing
