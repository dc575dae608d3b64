// `evermap experiment table1` interrupted and resumed (eval/table1_checkpoint.h):
// a run stopped by SIGTERM right after a stage (the hidden --stop-after test
// hook raises it) leaves progress.json naming the completed stages; a second
// run without --resume refuses the folder; --resume continues, and the
// table and every trial equal an uninterrupted run's. The uninterrupted run
// also keeps its rawlogs (--keep-rawlogs), which must not change a figure.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

std::string Q(const fs::path& p) { return ShellQuote(p.string()); }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One training day, a patrol every 4 hours (48 observations a day).
std::string Table1(const fs::path& out, const std::string& flags) {
  return "--quiet experiment table1 --world " + Q(SourceDir() / "ini/worlds/office.ini") +
         " --days 1 --period 240 --far-days 7 --ini " + Q(SourceDir() / "ini/places_features.ini") +
         " --temporal-ini " + Q(SourceDir() / "ini/temporal.ini") + " " + flags + " -o " + Q(out);
}

nlohmann::json Progress(const fs::path& out) { return nlohmann::json::parse(Slurp(out / "progress.json")); }

const std::vector<std::string> kResultFiles = {
    "table1.csv", "trials_images_next_day.csv", "trials_images_far_day.csv", "trials_occupancy_next_day.csv",
    "trials_occupancy_far_day.csv"};

TEST(Table1ResumeCli, AResumedRunEqualsAnUninterruptedOne) {
  TempDir dir;
  const fs::path full = dir.path() / "full", part = dir.path() / "part";
  const auto uninterrupted = EvermapWithoutLeakCheck(Table1(full, "--keep-rawlogs"));
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.err;
  EXPECT_EQ(Progress(full)["completed"], nlohmann::json({"training", "next_day", "far_day", "report"}));
  EXPECT_EQ(Progress(full)["complete"], true);
  for (const char* name : {"train", "next_day", "far_day"}) {
    const fs::path rawlog = full / "rawlogs" / (std::string(name) + ".rawlog");
    EXPECT_TRUE(fs::is_regular_file(rawlog)) << rawlog;
    EXPECT_TRUE(fs::is_directory(full / "rawlogs" / (std::string(name) + "_Images"))) << name;
    EXPECT_NE(uninterrupted.out.find("  rawlog: " + rawlog.string() + " ("), std::string::npos) << uninterrupted.out;
  }
  const auto info = Evermap("rawlog info --json " + Q(full / "rawlogs" / "next_day.rawlog"));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["entries"], 48 * 6);  // truth, place, odometry, sonar, panorama, RGB-D

  // Interrupted after the training: SIGTERM's exit, the stage recorded.
  const auto first = EvermapWithoutLeakCheck(Table1(part, "--stop-after training"));
  EXPECT_EQ(first.exit_code, 143) << first.err;
  EXPECT_EQ(Progress(part)["completed"], nlohmann::json({"training"}));
  EXPECT_EQ(Progress(part)["complete"], false);
  EXPECT_EQ(Progress(part)["training"]["frames"], 48);
  EXPECT_TRUE(fs::exists(part / "checkpoint" / "images.evpl"));
  EXPECT_TRUE(fs::exists(part / "checkpoint" / "occupancy.evtm"));
  EXPECT_FALSE(fs::exists(part / "table1.csv"));

  // Without --resume the folder is refused, untouched.
  const std::string progress_before = Slurp(part / "progress.json");
  const auto refused = EvermapWithoutLeakCheck(Table1(part, ""));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("exists and is not empty"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("lists training as completed"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  EXPECT_EQ(Slurp(part / "progress.json"), progress_before);
  // Nor is a resume with other settings.
  const auto other = EvermapWithoutLeakCheck(Table1(part, "--resume --seed 5"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("seed = 1, this run has 5"), std::string::npos) << other.err;

  // Resumed, interrupted again after the next day, resumed to the end.
  const auto second = EvermapWithoutLeakCheck(Table1(part, "--resume --stop-after next_day"));
  EXPECT_EQ(second.exit_code, 143) << second.err;
  EXPECT_EQ(Progress(part)["completed"], nlohmann::json({"training", "next_day"}));
  const auto third = EvermapWithoutLeakCheck(Table1(part, "--resume"));
  ASSERT_EQ(third.exit_code, 0) << third.err;
  EXPECT_NE(third.out.find("  resumed: training, next_day loaded from the checkpoint"), std::string::npos)
      << third.out;
  EXPECT_EQ(Progress(part)["complete"], true);
  for (const std::string& name : kResultFiles) {
    const std::string expected = Slurp(full / name);
    EXPECT_FALSE(expected.empty()) << name;
    EXPECT_EQ(Slurp(part / name), expected) << name;
  }
  // The console's table too (after its first line, which has the wall time).
  const auto tail = [](const std::string& out) { return out.substr(out.find('\n')); };
  EXPECT_EQ(tail(third.out).substr(0, tail(third.out).find("  resumed:")),
            tail(uninterrupted.out).substr(0, tail(uninterrupted.out).find("  rawlog:")));
}

TEST(Table1ResumeCli, ACorruptCheckpointIsAnErrorNamingTheFile) {
  TempDir dir;
  const fs::path out = dir.path() / "t";
  ASSERT_EQ(EvermapWithoutLeakCheck(Table1(out, "--stop-after training")).exit_code, 143);
  {
    std::fstream f(out / "checkpoint" / "occupancy.evtm", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x5a');
  }
  const auto r = EvermapWithoutLeakCheck(Table1(out, "--resume"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((out / "checkpoint" / "occupancy.evtm").string()), std::string::npos) << r.err;
  EXPECT_EQ(Progress(out)["completed"], nlohmann::json({"training"}));  // unchanged
}

}  // namespace
}  // namespace evermap::testing
