// `evermap places build | predict | localise | info` end to end on patrol
// rawlogs recorded by `evermap sim record` (two training days and a test
// day every two hours, small panoramas so the recording is quick), and their
// errors. The PNG of `predict` is decoded and checked for its marks.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Q(const std::filesystem::path& p) { return ShellQuote(p.string()); }
std::string Ini(const std::string& name) { return Q(SourceDir() / "ini" / name); }

class PlacesCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const auto fast = dir_->path() / "fast.ini";
    std::ofstream(fast) << "[sim_panorama]\nwidth = 64\nheight = 16\n\n[sim_record]\npatrol_period_min = 120\n";
    const auto fast2 = dir_->path() / "fast2.ini";
    std::ofstream(fast2) << "[sim_panorama]\nwidth = 64\nheight = 16\n\n[sim_record]\npatrol_period_min = 120\nseed = 2\n";
    const std::string world = Q(SourceDir() / "ini/worlds/office.ini");
    record_ok_ = EvermapWithoutLeakCheck("--quiet sim record --world " + world +
                                         " --scenario patrol --start 2026-11-02T00:00 --days 2 --ini " + Q(fast) +
                                         " -o " + Q(Path("train.rawlog")))
                         .exit_code == 0 &&
                 EvermapWithoutLeakCheck("--quiet sim record --world " + world +
                                         " --scenario patrol --start 2026-11-04T00:00 --days 1 --ini " + Q(fast2) +
                                         " -o " + Q(Path("test.rawlog")))
                         .exit_code == 0;
    build_ = new CommandResult(EvermapWithoutLeakCheck("--quiet places build --rawlog " + Q(Path("train.rawlog")) +
                                                       " --places " + Ini("places.ini") + " --ini " +
                                                       Ini("places_features.ini") + " -o " + Q(Path("office.evpl"))));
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
TempDir* PlacesCli::dir_ = nullptr;
bool PlacesCli::record_ok_ = false;
CommandResult* PlacesCli::build_ = nullptr;

const char* const kPlaces[] = {"kitchen", "meeting", "desk_north", "desk_south",
                               "printer", "entrance", "shelves",    "sofa"};

TEST_F(PlacesCli, BuildInfoPredictLocalise) {
  ASSERT_TRUE(record_ok_);
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  EXPECT_NE(build_->out.find("from 192 of 192 image frames, 8 places, orders 0..4"), std::string::npos)
      << build_->out;
  for (const char* place : kPlaces) {
    EXPECT_NE(build_->out.find(std::string("  ") + place + ": 24 observations, "), std::string::npos) << place;
  }

  const auto info = EvermapWithoutLeakCheck("places info --map " + Q(Path("office.evpl")));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("spectral feature places, 8 places, max order 4"), std::string::npos) << info.out;
  const auto json_info = EvermapWithoutLeakCheck("places info --json --map " + Q(Path("office.evpl")));
  ASSERT_EQ(json_info.exit_code, 0) << json_info.err;
  const auto j = nlohmann::json::parse(json_info.out);
  ASSERT_EQ(j["places"].size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    const auto& p = j["places"][i];
    EXPECT_EQ(p["name"], kPlaces[i]);
    EXPECT_EQ(p["observations"], 24);
    EXPECT_TRUE(p["fitted"].get<bool>());
    EXPECT_GT(p["features"].get<int>(), 100);
    EXPECT_LE(p["features"].get<int>(), j["max_features"].get<int>());
    EXPECT_GT(p["memory_bytes"]["total"].get<int64_t>(), 0);
    EXPECT_EQ(p["image"]["width"], 320);
    EXPECT_EQ(p["image"]["height"], 240);
  }

  // Predict with the top-k rule, so the number predicted is known.
  std::ofstream(Path("top.ini")) << "[places_prediction]\nrule = top_k\ntop_k = 50\n";
  const auto predict = EvermapWithoutLeakCheck("places predict --map " + Q(Path("office.evpl")) +
                                               " --place kitchen --at 2026-11-05T10:00 --order 2 --ini " +
                                               Q(Path("top.ini")) + " --png " + Q(Path("k.png")));
  ASSERT_EQ(predict.exit_code, 0) << predict.err;
  EXPECT_NE(predict.out.find("kitchen at 2026-11-05T10:00:00.000Z (order 2): 50 of "), std::string::npos)
      << predict.out;
  EXPECT_NE(predict.out.find("the 50 most probable"), std::string::npos) << predict.out;
  const cv::Mat png = cv::imread(Path("k.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.type(), CV_8UC3);
  EXPECT_EQ(png.cols, 420);        // the 320 px image, widened for the legend
  EXPECT_EQ(png.rows, 240 + 56);   // the image and the legend band
  int drawn = -1, other = -1;
  const size_t wrote = predict.out.find("wrote ");
  ASSERT_NE(wrote, std::string::npos) << predict.out;
  ASSERT_EQ(std::sscanf(predict.out.c_str() + predict.out.find(" (", wrote), " (%d predicted and %d other", &drawn,
                        &other),
            2)
      << predict.out;
  EXPECT_GT(drawn, 25);  // most of the 50 project into the image
  EXPECT_LE(drawn, 50);
  EXPECT_GT(other, 0);
  // The marks: yellow-to-green circles and red dots inside the image area.
  size_t red = 0, green_yellow = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const cv::Vec3b bgr = png.at<cv::Vec3b>(y, x);
      if (bgr == cv::Vec3b(0, 0, 255)) ++red;
      if (bgr[0] == 0 && bgr[1] >= 200 && bgr[2] < 100) ++green_yellow;  // the greener circles
    }
  }
  EXPECT_GT(red, static_cast<size_t>(other));  // each dot is a few pixels
  EXPECT_GT(green_yellow, 0u);

  const auto loc = EvermapWithoutLeakCheck("--quiet places localise --map " + Q(Path("office.evpl")) + " --rawlog " +
                                           Q(Path("test.rawlog")) + " --order 0..4 --csv " + Q(Path("loc.csv")));
  ASSERT_EQ(loc.exit_code, 0) << loc.err;
  int errors[5] = {-1, -1, -1, -1, -1};
  for (int order = 0; order <= 4; ++order) {
    const std::string key = "order " + std::to_string(order) + ": ";
    const size_t at = loc.out.rfind(key);
    ASSERT_NE(at, std::string::npos) << loc.out;
    int total = -1;
    ASSERT_EQ(std::sscanf(loc.out.c_str() + at + key.size(), "%d/%d", &errors[order], &total), 2) << loc.out;
    EXPECT_EQ(total, 96);
  }
  // Two days are enough for the daily light cycle: the best spectral order
  // beats the static map (which predicts few features above p = 0.5).
  EXPECT_LT(std::min({errors[1], errors[2], errors[3], errors[4]}), errors[0]) << loc.out;
  std::ifstream csv(Path("loc.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "stamp,order,truth,chosen,correct,d_kitchen,d_meeting,d_desk_north,d_desk_south,d_printer,d_entrance,"
            "d_shelves,d_sofa");
  int rows = 0, wrong = 0;
  for (std::string line; std::getline(csv, line);) {
    ++rows;
    const size_t c = line.find(',', line.find(',', line.find(',', line.find(',') + 1) + 1) + 1);
    if (line.compare(c + 1, 1, "0") == 0) ++wrong;
  }
  EXPECT_EQ(rows, 96 * 5);
  EXPECT_EQ(wrong, errors[0] + errors[1] + errors[2] + errors[3] + errors[4]);
}

TEST_F(PlacesCli, BadInputIsAClearError) {
  ASSERT_EQ(build_->exit_code, 0) << build_->err;
  const auto place = EvermapWithoutLeakCheck("places predict --map " + Q(Path("office.evpl")) +
                                             " --place nowhere --at 2026-11-05T10:00 --png " + Q(Path("x.png")));
  EXPECT_EQ(place.exit_code, 2);
  EXPECT_NE(place.err.find("places: kitchen, meeting"), std::string::npos) << place.err;
  EXPECT_FALSE(std::filesystem::exists(Path("x.png")));

  const auto order = EvermapWithoutLeakCheck("places localise --map " + Q(Path("office.evpl")) + " --rawlog " +
                                             Q(Path("test.rawlog")) + " --order 0..7");
  EXPECT_EQ(order.exit_code, 2);
  EXPECT_NE(order.err.find("--order"), std::string::npos) << order.err;

  auto bytes = ReadBytes(Path("office.evpl"));
  bytes.resize(bytes.size() / 2);
  WriteBytes(Path("cut.evpl"), bytes);
  for (const std::string& cmd : {std::string("places info --map "), std::string("places localise --rawlog ") +
                                                                         Q(Path("test.rawlog")) + " --map "}) {
    const auto cut = EvermapWithoutLeakCheck(cmd + Q(Path("cut.evpl")));
    EXPECT_EQ(cut.exit_code, 1) << cmd;
    EXPECT_NE(cut.err.find("cut.evpl"), std::string::npos) << cut.err;
  }

  std::ofstream(Path("bad.ini")) << "[places_frames]\nplace_radius = 1\n";
  const auto ini = EvermapWithoutLeakCheck("places build --rawlog " + Q(Path("train.rawlog")) + " --places " +
                                           Ini("places.ini") + " --ini " + Q(Path("bad.ini")) + " -o " +
                                           Q(Path("z.evpl")));
  EXPECT_EQ(ini.exit_code, 1);
  EXPECT_NE(ini.err.find("bad.ini"), std::string::npos) << ini.err;
  EXPECT_NE(ini.err.find("place_radius"), std::string::npos) << ini.err;
  EXPECT_NE(ini.err.find("unknown key"), std::string::npos) << ini.err;
  EXPECT_FALSE(std::filesystem::exists(Path("z.evpl")));

  std::ofstream(Path("far.ini")) << "[places_frames]\nplace_radius_m = 0.001\n";
  const auto far = EvermapWithoutLeakCheck("places build --rawlog " + Q(Path("train.rawlog")) + " --places " +
                                           Ini("places.ini") + " --ini " + Q(Path("far.ini")) + " -o " +
                                           Q(Path("z.evpl")));
  EXPECT_EQ(far.exit_code, 1);
  EXPECT_NE(far.err.find("no image frame with odometry within place_radius_m"), std::string::npos) << far.err;
  EXPECT_FALSE(std::filesystem::exists(Path("z.evpl")));

  const auto missing = EvermapWithoutLeakCheck("places build --rawlog " + Q(Path("nope.rawlog")) + " --places " +
                                               Ini("places.ini") + " -o " + Q(Path("z.evpl")));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("nope.rawlog"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(Path("z.evpl")));

  const auto same = EvermapWithoutLeakCheck("places build --rawlog " + Q(Path("train.rawlog")) + " --places " +
                                            Ini("places.ini") + " -o " + Q(Path("train.rawlog")));
  EXPECT_EQ(same.exit_code, 2) << same.err;  // the output policy: an output that is an input
}

}  // namespace
}  // namespace evermap::testing
