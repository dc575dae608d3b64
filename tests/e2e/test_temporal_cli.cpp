// `evermap temporal build | predict | localise | info` end to end on patrol
// rawlogs recorded by `evermap sim record` (two training days and a test
// day, small panoramas so the recording is quick), and their errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Q(const std::filesystem::path& p) { return ShellQuote(p.string()); }
std::string Ini(const std::string& name) { return Q(SourceDir() / "ini" / name); }

class TemporalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto fast = dir_->path() / "fast.ini";
    std::ofstream(fast) << "[sim_panorama]\nwidth = 64\nheight = 16\n\n[sim_record]\npatrol_period_min = 120\n";
    const std::string world = Q(SourceDir() / "ini/worlds/office.ini");
    record_ok_ =
        EvermapWithoutLeakCheck("--quiet sim record --world " + world + " --scenario patrol --start 2026-11-02T00:00 --days 2 --ini " +
                Q(fast) + " -o " + Q(Path("train.rawlog")))
                .exit_code == 0 &&
        EvermapWithoutLeakCheck("--quiet sim record --world " + world + " --scenario patrol --start 2026-11-04T00:00 --days 1 --ini " +
                Q(fast) + " -o " + Q(Path("test.rawlog")))
                .exit_code == 0;
    build_ = new CommandResult(EvermapWithoutLeakCheck("--quiet temporal build --rawlog " + Q(Path("train.rawlog")) + " --places " +
                                       Ini("places.ini") + " --ini " + Ini("temporal.ini") + " -o " +
                                       Q(Path("office.evtm"))));
  }
  static void TearDownTestSuite() {
    delete build_;
    delete dir_;
  }
  static std::filesystem::path Path(const std::string& name) { return dir_->path() / name; }

  static TempDir* dir_;
  static bool record_ok_;
  static CommandResult* build_;
};
TempDir* TemporalCli::dir_ = nullptr;
bool TemporalCli::record_ok_ = false;
CommandResult* TemporalCli::build_ = nullptr;

TEST_F(TemporalCli, BuildInfoPredictLocalise) {
  ASSERT_TRUE(record_ok_);
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  EXPECT_NE(build_->out.find("from 192 of 192 range frames"), std::string::npos) << build_->out;
  EXPECT_NE(build_->out.find("resolution 0.25 m"), std::string::npos) << build_->out;

  const auto info = EvermapWithoutLeakCheck("temporal info --map " + Q(Path("office.evtm")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("8 places"), std::string::npos) << info.out;
  for (const char* place : {"kitchen", "meeting", "desk_north", "desk_south", "printer", "entrance", "shelves", "sofa"}) {
    EXPECT_NE(info.out.find(std::string("  ") + place + ": "), std::string::npos) << place;
  }

  const auto predict = EvermapWithoutLeakCheck("temporal predict --map " + Q(Path("office.evtm")) +
                               " --place meeting --at 2026-11-05T10:00 -o " + Q(Path("m.bt")) + " --png " +
                               Q(Path("m.png")) + " --3dscene " + Q(Path("m.3Dscene")) + " --dynamics " +
                               Q(Path("md.png")));
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  const auto bt = ReadBytes(Path("m.bt"));
  const std::string head(bt.begin(), bt.begin() + std::min<size_t>(bt.size(), 26));
  EXPECT_EQ(head, "# Octomap OcTree binary fi");
  for (const char* f : {"m.png", "md.png", "m.3Dscene"}) EXPECT_GT(std::filesystem::file_size(Path(f)), 100u) << f;

  const auto loc = EvermapWithoutLeakCheck("--quiet temporal localise --map " + Q(Path("office.evtm")) + " --rawlog " +
                           Q(Path("test.rawlog")) + " --ini " + Ini("temporal.ini") + " --order 0..4 --csv " +
                           Q(Path("loc.csv")));
  ASSERT_EQ(loc.exit_code, 0) << loc.err;
  // One error-rate line per order; the occupancy of a place tells it apart
  // from the others for most frames even after two days of training.
  for (int order = 0; order <= 4; ++order) {
    const std::string key = "order " + std::to_string(order) + ": ";
    const size_t at = loc.out.rfind(key);
    ASSERT_NE(at, std::string::npos) << loc.out;
    int wrong = -1, total = -1;
    ASSERT_EQ(std::sscanf(loc.out.c_str() + at + key.size(), "%d/%d", &wrong, &total), 2) << loc.out;
    EXPECT_EQ(total, 96);
    EXPECT_LE(wrong, 24) << "order " << order;  // at most 25 % wrong
  }
  std::ifstream csv(Path("loc.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("stamp,order,truth,chosen,correct,d_kitchen,", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 96 * 5);
}

TEST_F(TemporalCli, BadInputIsAClearError) {
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  const auto place = EvermapWithoutLeakCheck("temporal predict --map " + Q(Path("office.evtm")) +
                             " --place nowhere --at 2026-11-05T10:00 -o " + Q(Path("x.bt")));
  EXPECT_EQ(place.exit_code, 2);
  EXPECT_NE(place.err.find("places: kitchen, meeting"), std::string::npos) << place.err;
  EXPECT_FALSE(std::filesystem::exists(Path("x.bt")));

  auto bytes = ReadBytes(Path("office.evtm"));
  bytes.resize(bytes.size() / 2);
  WriteBytes(Path("cut.evtm"), bytes);
  const auto cut = EvermapWithoutLeakCheck("temporal info --map " + Q(Path("cut.evtm")));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_NE(cut.err.find("cut.evtm"), std::string::npos) << cut.err;

  std::ofstream(Path("bad.ini")) << "[temporal_octree]\nresolution = 1\n";
  const auto ini = EvermapWithoutLeakCheck("temporal build --rawlog " + Q(Path("train.rawlog")) + " --places " + Ini("places.ini") +
                           " --ini " + Q(Path("bad.ini")) + " -o " + Q(Path("z.evtm")));
  EXPECT_EQ(ini.exit_code, 1);
  EXPECT_NE(ini.err.find("resolution"), std::string::npos) << ini.err;
  EXPECT_NE(ini.err.find("unknown key"), std::string::npos) << ini.err;

  const auto missing = EvermapWithoutLeakCheck("temporal build --rawlog " + Q(Path("nope.rawlog")) + " --places " +
                               Ini("places.ini") + " -o " + Q(Path("z.evtm")));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope.rawlog"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(Path("z.evtm")));
}

}  // namespace
}  // namespace evermap::testing
