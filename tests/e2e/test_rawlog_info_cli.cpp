// `evermap rawlog info` end to end on the shipped rawlogs and damaged copies.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Shipped(const std::string& name) {
  return ShellQuote((SourceDir() / "rawlogs" / name).string());
}

TEST(RawlogInfoCli, ReportsTheTelecomLoop) {
  const auto r = Evermap("rawlog info " + Shipped("telecom_faculty_loop.rawlog"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status:   clean end of file"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("format:   action/sensory-frame pairs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("entries:  449"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("CActionRobotMovement2D"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("361 values/scan"), std::string::npos) << r.out;
}

TEST(RawlogInfoCli, JsonCarriesTheFigures) {
  const auto r = Evermap("rawlog info --json " + Shipped("kinect_frame.rawlog"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "clean");
  EXPECT_EQ(j["entries"], 1);
  EXPECT_EQ(j["compressed"], true);
  EXPECT_EQ(j["observation_classes"]["CObservation3DRangeScan"], 1);
  ASSERT_EQ(j["sensors"].size(), 1u);
  EXPECT_EQ(j["sensors"][0]["label"], "OPENNI2");
  EXPECT_EQ(j["sensors"][0]["image_sizes"][0]["width"], 640);
  EXPECT_EQ(j["sensors"][0]["image_sizes"][0]["height"], 480);
}

TEST(RawlogInfoCli, WritesTheReportAtomicallyWithOutput) {
  TempDir dir;
  const auto out = dir / "report.json";
  const auto r = Evermap("rawlog info --json -o " + ShellQuote(out.string()) + " " +
                         Shipped("telecom_faculty_loop.rawlog"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto bytes = ReadBytes(out);
  EXPECT_EQ(nlohmann::json::parse(bytes.begin(), bytes.end())["entries"], 449);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u) << "temporary files left behind";
}

TEST(RawlogInfoCli, TruncatedAndEmptyFilesExitWithOne) {
  TempDir dir;
  const auto plain = ReadUncompressed(SourceDir() / "rawlogs" / "telecom_faculty_loop.rawlog");
  const auto cut = dir / "cut.rawlog";
  WriteBytes(cut, std::vector<uint8_t>(plain.begin(), plain.begin() + plain.size() / 2));
  auto r = Evermap("rawlog info " + ShellQuote(cut.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at byte offset"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("entries:"), std::string::npos) << "the partial report is still printed";

  const auto empty = dir / "empty.rawlog";
  WriteBytes(empty, {});
  r = Evermap("rawlog info " + ShellQuote(empty.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
}

TEST(RawlogInfoCli, MissingFileAndBadConfigExitWithOne) {
  auto r = Evermap("rawlog info /nonexistent/x.rawlog");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/x.rawlog"), std::string::npos) << r.err;

  TempDir dir;
  const auto ini = dir / "bad.ini";
  const std::string text = "[rawlog_reader]\nstall_timeout_sec = 3\n";
  WriteBytes(ini, std::vector<uint8_t>(text.begin(), text.end()));
  r = Evermap("rawlog info --ini " + ShellQuote(ini.string()) + " " +
              Shipped("telecom_faculty_loop.rawlog"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("stall_timeout_sec"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.ini"), std::string::npos) << r.err;
}

TEST(RawlogInfoCli, ShippedIniIsAccepted) {
  const auto r = Evermap("rawlog info --quiet --ini " +
                         ShellQuote((SourceDir() / "ini/rawlog.ini").string()) + " " +
                         Shipped("kinect_frame.rawlog"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace evermap::testing
