// Relative pose on real photos used as panoramas (panorama_fixtures.h): a
// circular shift by dx columns is an exact yaw of 360 deg * dx / W with no
// translation, so both models must report a rotation-only estimate of it.
#include <gtest/gtest.h>

#include <numbers>
#include <random>
#include <tuple>

#include <opencv2/core.hpp>

#include "evermap/vision/angles.h"
#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "panorama_fixtures.h"

namespace evermap::vision {
namespace {

using testing::kPanoHeight;
using testing::kPanoWidth;
using testing::ShiftColumns;
using testing::View;

RelativePose PoseBetween(const cv::Mat& reference, const cv::Mat& query, PoseModel model) {
  const EquirectCamera camera = EquirectCamera::SquarePixels(kPanoWidth, kPanoHeight);
  FeatureExtractor extractor(FeatureOptions{});
  const SphericalView ref = extractor.Extract(View(reference), camera);
  const SphericalView qry = extractor.Extract(View(query), camera);
  const std::vector<Match> matches =
      MatchDescriptors(qry.descriptors(), ref.descriptors(), MatchOptions{});
  RelativePoseOptions o;
  o.model = model;
  std::mt19937_64 rng(o.seed);
  return EstimateRelativePose(ref, qry, matches, o, rng);
}

class ShiftedPanoramaPose : public ::testing::TestWithParam<std::tuple<int, int, PoseModel>> {};

TEST_P(ShiftedPanoramaPose, RotationOnlyYawWithinTwoTenthsOfADegree) {
  const auto [pano_index, dx, model] = GetParam();
  const cv::Mat pano = pano_index == 0 ? testing::PanoramaA() : testing::PanoramaB();
  const RelativePose p = PoseBetween(pano, ShiftColumns(pano, dx), model);
  ASSERT_EQ(p.status, PoseStatus::kRotationOnly)
      << PoseStatusName(p.status) << " pose " << p.pose_inliers << " rotation "
      << p.rotation_inliers << " of " << p.matches;
  const double truth = WrapToPi(2 * std::numbers::pi * dx / kPanoWidth);
  EXPECT_NEAR(RadToDeg(WrapToPi(*p.yaw_rad - truth)), 0.0, 0.2) << "dx " << dx;
  // No roll or pitch either.
  EXPECT_NEAR((*p.rotation)(2, 2), 1.0, 1e-4);
  EXPECT_GE(p.inliers, 100);
  EXPECT_GE(p.inliers, 0.8 * p.matches);
}

INSTANTIATE_TEST_SUITE_P(
    RealPhotos, ShiftedPanoramaPose,
    ::testing::Combine(::testing::Values(0, 1), ::testing::Values(37, 300, 512, -200, -411),
                       ::testing::Values(PoseModel::kPlanar, PoseModel::kGeneral)));

TEST(PanoramaPose, BlankAndUniformImagesHaveNoFeatures) {
  const cv::Mat pano = testing::PanoramaA();
  for (int grey : {0, 128}) {
    const cv::Mat flat(kPanoHeight, kPanoWidth, CV_8UC1, cv::Scalar(grey));
    const RelativePose p = PoseBetween(pano, flat, PoseModel::kPlanar);
    EXPECT_EQ(p.status, PoseStatus::kNoFeatures) << PoseStatusName(p.status);
    EXPECT_FALSE(p.yaw_rad.has_value());
  }
}

TEST(PanoramaPose, UnrelatedPanoramasGiveNoEstimate) {
  const RelativePose p = PoseBetween(testing::PanoramaA(), testing::PanoramaB(), PoseModel::kPlanar);
  EXPECT_FALSE(p.ok()) << PoseStatusName(p.status) << " inliers " << p.inliers << " of "
                       << p.matches;
  EXPECT_FALSE(p.yaw_rad.has_value());
}

}  // namespace
}  // namespace evermap::vision
