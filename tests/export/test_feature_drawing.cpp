// Feature drawing: circles at the keypoints, their size, coloured by
// response rank (blue weakest, red strongest), the input left untouched;
// images written by extension through image_file.h.
#include "evermap/export/feature_drawing.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "evermap/core/error.h"
#include "evermap/export/image_file.h"
#include "evermap/vision/spherical_view.h"
#include "test_files.h"

namespace evermap::exporting {
namespace {

vision::SphericalView ThreeFeatures() {
  const vision::EquirectCamera camera = vision::EquirectCamera::SquarePixels(400, 200);
  std::vector<vision::ViewKeypoint> keypoints = {
      {.pixel = {100, 100}, .response = 5.0f, .size_px = 20.0f},   // strongest
      {.pixel = {200, 100}, .response = 1.0f, .size_px = 20.0f},   // weakest
      {.pixel = {300, 100}, .response = 3.0f, .size_px = 1.0f}};   // middle, tiny: radius 2
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, 32);
  const std::vector<uint8_t> row(32, 0);
  for (size_t i = 0; i < keypoints.size(); ++i) descriptors.AppendBinary(row);
  return vision::SphericalView(camera, vision::DetectorKind::kOrbUpright, keypoints, descriptors);
}

TEST(FeatureDrawing, CirclesColouredByResponseRank) {
  const cv::Mat image(200, 400, CV_8UC3, cv::Scalar(0, 0, 0));
  const cv::Mat drawn = DrawFeatures(image, ThreeFeatures());
  ASSERT_EQ(drawn.size(), image.size());
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0) << "the input is not drawn on";
  // A circle of radius size / 2 = 10: its top point; the centre stays black.
  const cv::Vec3b strong = drawn.at<cv::Vec3b>(90, 100), weak = drawn.at<cv::Vec3b>(90, 200);
  EXPECT_GT(strong[2], 100) << strong;  // red
  EXPECT_LT(strong[0], 30) << strong;
  EXPECT_GT(weak[0], 100) << weak;  // blue
  EXPECT_LT(weak[2], 30) << weak;
  EXPECT_EQ(drawn.at<cv::Vec3b>(100, 100), cv::Vec3b(0, 0, 0));
  // The middle one is green, at the minimum radius of 2 px.
  const cv::Vec3b mid = drawn.at<cv::Vec3b>(98, 300);
  EXPECT_GT(mid[1], 100) << mid;
  EXPECT_EQ(drawn.at<cv::Vec3b>(90, 300), cv::Vec3b(0, 0, 0));
}

TEST(FeatureDrawing, WrittenByExtension) {
  const cv::Mat drawn = DrawFeatures(cv::Mat(200, 400, CV_8UC3, cv::Scalar(40, 40, 40)), ThreeFeatures());
  const testing::TempDir dir;
  for (const char* ext : {".png", ".jpg", ".bmp"}) {
    const std::string path = (dir / (std::string("f") + ext)).string();
    WriteImage(path, drawn, ext);
    const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_EQ(back.size(), drawn.size()) << ext;
    if (std::string(ext) != ".jpg") {
      EXPECT_EQ(cv::norm(back, drawn, cv::NORM_INF), 0.0) << ext;
    }
  }
  // PNG keeps 16-bit images (the simulator's depth).
  const cv::Mat depth(4, 5, CV_16UC1, cv::Scalar(54321));
  WritePng((dir / "d.png").string(), depth);
  const cv::Mat back = cv::imread((dir / "d.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_16UC1);
  EXPECT_EQ(back.at<uint16_t>(2, 3), 54321);
  EXPECT_THROW(WritePng((dir / "missing" / "d.png").string(), depth), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

}  // namespace
}  // namespace evermap::exporting
