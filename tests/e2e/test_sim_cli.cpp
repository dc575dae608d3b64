// `evermap sim record | render | world | events` end to end, and the
// recorded rawlogs read back by evermap and by MRPT's rawlog-edit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string OfficeWorld() { return ShellQuote((SourceDir() / "ini" / "worlds" / "office.ini").string()); }

// A small patrol: two rounds of the 8 places (16 visits).
std::string WriteShortPatrolIni(const TempDir& dir) {
  const std::string path = (dir.path() / "sim.ini").string();
  std::ofstream(path) << "[sim_record]\npatrol_period_min = 720\n";
  return path;
}

TEST(SimCli, RecordsAPatrolThatEvermapAndRawlogEditRead) {
  TempDir dir;
  const std::string rawlog = (dir.path() / "patrol.rawlog").string();
  const auto r = Evermap("sim record --world " + OfficeWorld() + " --scenario patrol --start 2026-11-03T00:00 --ini " +
                         ShellQuote(WriteShortPatrolIni(dir)) + " -o " + ShellQuote(rawlog) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["runs"], 16);
  EXPECT_EQ(j["by_label"]["PANO"], 16);
  EXPECT_EQ(j["by_label"]["RGBD"], 16);
  EXPECT_EQ(j["first"], "2026-11-03T00:00:00.000Z");

  const auto info = Evermap("rawlog info --json " + ShellQuote(rawlog));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto ij = nlohmann::json::parse(info.out);
  EXPECT_EQ(ij["status"], "clean");
  EXPECT_EQ(ij["format"], "plain observations");
  EXPECT_EQ(ij["entries"], 16 * 6);
  EXPECT_EQ(ij["observation_classes"]["CObservationImage"], 16);
  EXPECT_EQ(ij["observation_classes"]["CObservation3DRangeScan"], 16);
  EXPECT_EQ(ij["observation_classes"]["CObservationRobotPose"], 16);

  if (std::filesystem::exists("/usr/bin/rawlog-edit")) {
    const auto edit = RunCommand("/usr/bin/rawlog-edit --info -i " + ShellQuote(rawlog));
    ASSERT_EQ(edit.exit_code, 0) << edit.err;
    EXPECT_NE(edit.out.find("Overall number of objects         : 96"), std::string::npos) << edit.out;
    EXPECT_NE(edit.out.find("Observations format               : Yes"), std::string::npos) << edit.out;
  }
}

TEST(SimCli, RecordingTwiceGivesIdenticalFiles) {
  TempDir dir;
  const std::string ini = WriteShortPatrolIni(dir);
  for (const char* name : {"a.rawlog", "b.rawlog"}) {
    const auto r = Evermap("sim record --world " + OfficeWorld() + " --scenario patrol --start 2026-11-04T00:00 --ini " +
                           ShellQuote(ini) + " -o " + ShellQuote((dir.path() / name).string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(ReadBytes(dir.path() / "a.rawlog"), ReadBytes(dir.path() / "b.rawlog"));
}

TEST(SimCli, RendersAPanoramaAndTheRgbdView) {
  TempDir dir;
  const auto pano = dir.path() / "pano.png", colour = dir.path() / "rgbd.png", depth = dir.path() / "depth.png";
  const auto r = Evermap("sim render --world " + OfficeWorld() + " --at 2026-11-03T10:00 --pose 5,6,0 -o " +
                         ShellQuote(pano.string()) + " --rgbd " + ShellQuote(colour.string()) + " --depth " +
                         ShellQuote(depth.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(pano), 10000u);
  EXPECT_GT(std::filesystem::file_size(colour), 1000u);
  EXPECT_GT(std::filesystem::file_size(depth), 1000u);
}

TEST(SimCli, ExportsTheWorldAndListsEvents) {
  TempDir dir;
  const auto scene = dir.path() / "office.3Dscene", plan = dir.path() / "plan.png";
  const auto w = Evermap("sim world --world " + OfficeWorld() + " --export " + ShellQuote(scene.string()) + " --plan " +
                         ShellQuote(plan.string()) + " --json");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const auto j = nlohmann::json::parse(w.out);
  EXPECT_EQ(j["places"].size(), 8u);
  EXPECT_EQ(j["route"].size(), 10u);
  EXPECT_GT(std::filesystem::file_size(scene), 10000u);
  EXPECT_GT(std::filesystem::file_size(plan), 10000u);

  const auto e = Evermap("sim events --world " + OfficeWorld() + " --from 2026-11-03T00:00 --to 2026-11-04T00:00 --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto events = nlohmann::json::parse(e.out);
  EXPECT_GT(events.size(), 10u);  // a working Tuesday: people, doors, lamps, the meeting
}

TEST(SimCli, BadWorldFileIsAClearError) {
  TempDir dir;
  const std::string bad = (dir.path() / "bad.ini").string();
  std::ifstream in((SourceDir() / "ini" / "worlds" / "office.ini").string());
  std::stringstream text;
  text << in.rdbuf() << "\n[world]\nbogus_key = 1\n";
  std::ofstream(bad) << text.str();
  const auto r = Evermap("sim events --world " + ShellQuote(bad) + " --from 2026-11-03 --to 2026-11-04");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.ini"), std::string::npos) << r.err;
}

TEST(SimCli, BadPoseIsAUsageError) {
  TempDir dir;
  const auto r = Evermap("sim render --world " + OfficeWorld() + " --at 2026-11-03T10:00 --pose 5,6 -o " +
                         ShellQuote((dir.path() / "p.png").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("x,y,yaw_deg"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evermap::testing
