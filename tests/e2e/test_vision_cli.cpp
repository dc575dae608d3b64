// `evermap vision ...` end to end on real photos used as panoramas
// (tests/support/panorama_fixtures.h): a circular shift by dx columns is an
// exact yaw of 360 deg * dx / W.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include "panorama_fixtures.h"
#include "cli.h"

namespace evermap::testing {
namespace {

using vision::testing::kPanoWidth;

std::string WritePng(const TempDir& dir, const std::string& name, const cv::Mat& image) {
  const auto path = dir / name;
  EXPECT_TRUE(cv::imwrite(path.string(), image));
  return ShellQuote(path.string());
}

TEST(VisionCli, MatchShiftedPanoramaGivesItsYaw) {
  TempDir dir;
  const cv::Mat pano = vision::testing::PanoramaA();
  const std::string a = WritePng(dir, "a.png", pano);
  for (int dx : {300, -150}) {
    const std::string b = WritePng(dir, "b.png", vision::testing::ShiftColumns(pano, dx));
    for (const char* model : {"planar", "general"}) {
      SCOPED_TRACE(std::string(model) + " dx " + std::to_string(dx));
      const auto r = Evermap("vision match " + a + " " + b + " --json --model " + model + " --ini " +
                             ShellQuote((SourceDir() / "ini/vision.ini").string()));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["status"], "rotation only");
      EXPECT_EQ(j["model"], model);
      const double truth = 360.0 * dx / kPanoWidth;
      EXPECT_NEAR(j["yaw_deg"].get<double>(), truth, 0.2);
      EXPECT_NEAR(j["yaw_histogram"]["yaw_deg"].get<double>(), truth, 0.2);
      EXPECT_GE(j["inliers"].get<int>(), 100);
      EXPECT_LE(j["inliers"].get<int>(), j["matches"].get<int>());
      EXPECT_TRUE(j["translation_direction"].is_null());
      EXPECT_NEAR(j["axis_angle"]["angle_deg"].get<double>(), std::abs(truth), 0.2);
      EXPECT_EQ(j["rotation"].size(), 3u);
      EXPECT_GT(j["time_ms"]["total"].get<double>(), 0.0);
    }
  }
  const auto r = Evermap("vision match " + a + " " + a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status: rotation only"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("yaw: 0.000 deg"), std::string::npos) << r.out;
}

TEST(VisionCli, BlankImageIsNoEstimate) {
  TempDir dir;
  const std::string a = WritePng(dir, "a.png", vision::testing::PanoramaA());
  const std::string blank =
      WritePng(dir, "blank.png", cv::Mat(320, 1024, CV_8UC1, cv::Scalar(128)));
  const auto r = Evermap("vision match " + a + " " + blank + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no features");
  EXPECT_TRUE(j["yaw_deg"].is_null());
  EXPECT_TRUE(j["rotation"].is_null());
}

TEST(VisionCli, FeaturesDrawsAndCounts) {
  TempDir dir;
  const std::string a = WritePng(dir, "a.png", vision::testing::PanoramaA());
  const auto out = dir / "drawn.png";
  const auto r = Evermap("vision features " + a + " -o " + ShellQuote(out.string()) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["features"].get<int>(), 500);
  EXPECT_LE(j["features"].get<int>(), 1000);
  EXPECT_EQ(j["detector"], "orb_upright");
  const cv::Mat drawn = cv::imread(out.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(drawn.empty());
  EXPECT_EQ(drawn.cols, 1024);
  EXPECT_EQ(drawn.rows, 320);
  EXPECT_EQ(drawn.channels(), 3);
}

TEST(VisionCli, BadInputsAreClearErrors) {
  TempDir dir;
  const std::string a = WritePng(dir, "a.png", vision::testing::PanoramaA());
  auto r = Evermap("vision match " + a + " " + ShellQuote((dir / "missing.png").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;

  const auto junk = dir / "junk.png";
  WriteBytes(junk, {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'});
  r = Evermap("vision features " + ShellQuote(junk.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;

  const auto ini = dir / "bad.ini";
  const std::string text = "[vision_relative_pose]\nconfidence = 2\n";
  WriteBytes(ini, std::vector<uint8_t>(text.begin(), text.end()));
  r = Evermap("vision match " + a + " " + a + " --ini " + ShellQuote(ini.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("confidence"), std::string::npos) << r.err;

  r = Evermap("vision features " + a + " -o " + ShellQuote((dir / "x.gif").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.gif"));
  r = Evermap("vision match " + a);
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace evermap::testing
