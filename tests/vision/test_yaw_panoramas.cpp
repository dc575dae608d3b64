// Known truth: a panorama circularly shifted right by dx columns is exactly
// the view after a yaw of +360 deg * dx / W. Real photos (mrpt-common's
// datasets) stand in for panoramas.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <tuple>

#include <opencv2/core.hpp>

#include "evermap/core/error.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/yaw_histogram.h"
#include "panorama_fixtures.h"

namespace evermap::vision {
namespace {

using testing::kPanoHeight;
using testing::kPanoWidth;
using testing::ShiftColumns;
using testing::View;

const EquirectCamera& Camera() {
  static const EquirectCamera camera = EquirectCamera::SquarePixels(kPanoWidth, kPanoHeight);
  return camera;
}

YawEstimate EstimateBetween(const cv::Mat& reference, const cv::Mat& query, DetectorKind kind) {
  FeatureOptions fo;
  fo.detector = kind;
  FeatureExtractor extractor(fo);
  const SphericalView ref = extractor.Extract(View(reference), Camera());
  const SphericalView qry = extractor.Extract(View(query), Camera());
  const std::vector<Match> matches =
      MatchDescriptors(qry.descriptors(), ref.descriptors(), MatchOptions{});
  return EstimateYaw(ref, qry, matches, YawHistogramOptions{});
}

class ShiftedPanorama : public ::testing::TestWithParam<std::tuple<int, int, DetectorKind>> {};

TEST_P(ShiftedPanorama, YawWithinTwoTenthsOfADegree) {
  const auto [pano_index, dx, kind] = GetParam();
  const cv::Mat pano = pano_index == 0 ? testing::PanoramaA() : testing::PanoramaB();
  const cv::Mat shifted = ShiftColumns(pano, dx);
  const YawEstimate est = EstimateBetween(pano, shifted, kind);
  ASSERT_TRUE(est.ok()) << YawStatusName(est.status) << " matches " << est.matches << " inliers "
                        << est.inliers;
  const double truth = WrapToPi(2 * std::numbers::pi * dx / kPanoWidth);
  EXPECT_NEAR(RadToDeg(WrapToPi(*est.yaw_rad - truth)), 0.0, 0.2)
      << "dx " << dx << " truth " << RadToDeg(truth) << " deg, inliers " << est.inliers << "/"
      << est.matches;
  EXPECT_GE(est.inliers, 50);
}

INSTANTIATE_TEST_SUITE_P(
    Orb, ShiftedPanorama,
    ::testing::Combine(::testing::Values(0, 1), ::testing::Values(0, 1, 37, -150, 256, 511, 512, 700),
                       ::testing::Values(DetectorKind::kOrbUpright)));
INSTANTIATE_TEST_SUITE_P(
    OtherDetectors, ShiftedPanorama,
    ::testing::Combine(::testing::Values(0), ::testing::Values(-301, 423),
                       ::testing::Values(DetectorKind::kAkazeUpright, DetectorKind::kSift,
                                         DetectorKind::kOrb)));

// The sign, spelled out: the scene moving RIGHT in the image (dx > 0) is a
// counter-clockwise (positive) yaw; moving left is negative.
TEST(YawSign, SceneMovingRightIsPositiveYaw) {
  const cv::Mat pano = testing::PanoramaA();
  const YawEstimate right = EstimateBetween(pano, ShiftColumns(pano, 64), DetectorKind::kOrbUpright);
  const YawEstimate left = EstimateBetween(pano, ShiftColumns(pano, -64), DetectorKind::kOrbUpright);
  ASSERT_TRUE(right.ok() && left.ok());
  EXPECT_NEAR(RadToDeg(*right.yaw_rad), 22.5, 0.2);
  EXPECT_NEAR(RadToDeg(*left.yaw_rad), -22.5, 0.2);
}

TEST(YawDegenerate, BlankImageGivesNoEstimate) {
  const cv::Mat pano = testing::PanoramaA();
  const cv::Mat blank(kPanoHeight, kPanoWidth, CV_8UC1, cv::Scalar(128));
  for (const auto& [ref, qry] : {std::pair{blank, blank}, std::pair{pano, blank}, std::pair{blank, pano}}) {
    const YawEstimate est = EstimateBetween(ref, qry, DetectorKind::kOrbUpright);
    EXPECT_FALSE(est.ok());
    EXPECT_FALSE(est.yaw_rad.has_value());
    EXPECT_EQ(est.status, YawStatus::kTooFewMatches);
    EXPECT_EQ(est.matches, 0);
  }
}

TEST(YawDegenerate, UnrelatedImagesGiveNoEstimate) {
  // Independent noise images (fixed seeds): plenty of features, no true match.
  cv::Mat a(kPanoHeight, kPanoWidth, CV_8UC1), b(kPanoHeight, kPanoWidth, CV_8UC1);
  cv::RNG rng_a(12345), rng_b(67890);
  rng_a.fill(a, cv::RNG::UNIFORM, 0, 256);
  rng_b.fill(b, cv::RNG::UNIFORM, 0, 256);
  const YawEstimate est = EstimateBetween(a, b, DetectorKind::kOrbUpright);
  EXPECT_FALSE(est.ok()) << "yaw " << RadToDeg(est.yaw_rad.value_or(0)) << " inliers "
                         << est.inliers << "/" << est.matches;
  EXPECT_FALSE(est.yaw_rad.has_value());
}

// The whole chain through MatchAgainstViews: the query (PanoramaA yawed by
// 30 deg) matches its own place far better than the other panorama.
TEST(OneQueryManyViews, PerViewCountsAndYaw) {
  FeatureExtractor extractor{FeatureOptions{}};
  const std::vector<SphericalView> stored = {
      extractor.Extract(View(testing::PanoramaB()), Camera()),
      extractor.Extract(View(testing::PanoramaA()), Camera())};
  const SphericalView query =
      extractor.Extract(View(ShiftColumns(testing::PanoramaA(), kPanoWidth / 12)), Camera());
  const auto results = MatchAgainstViews(query, stored, MatchOptions{});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_GT(results[1].matches.size(), 5 * results[0].matches.size());
  const YawEstimate est = EstimateYaw(stored[1], query, results[1].matches, YawHistogramOptions{});
  ASSERT_TRUE(est.ok());
  EXPECT_NEAR(RadToDeg(*est.yaw_rad), 30.0, 0.2);

  FeatureOptions oriented;
  oriented.detector = DetectorKind::kOrb;
  const std::vector<SphericalView> mixed = {
      FeatureExtractor(oriented).Extract(View(testing::PanoramaA()), Camera())};
  EXPECT_THROW(MatchAgainstViews(query, mixed, MatchOptions{}), DataError);
}

}  // namespace
}  // namespace evermap::vision
