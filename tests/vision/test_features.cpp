#include "evermap/vision/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include <opencv2/core.hpp>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/matching.h"
#include "panorama_fixtures.h"

namespace evermap::vision {
namespace {

using testing::kPanoHeight;
using testing::kPanoWidth;
using testing::View;

const EquirectCamera kCamera = EquirectCamera::SquarePixels(kPanoWidth, kPanoHeight);

SphericalView Extract(const cv::Mat& image, FeatureOptions o = {}) {
  FeatureExtractor extractor(o);
  return extractor.Extract(View(image), kCamera);
}

TEST(FeatureOptions, FromConfig) {
  const auto ini = config::IniFile::FromString(
      "[features]\ndetector = sift\nmax_features = 500\nbucket_cols = 8\nbucket_rows = 2\n"
      "elevation_min_deg = -20\nelevation_max_deg = 45\nfast_threshold = 12\n",
      "features.ini");
  const auto o = config::LoadOptions<FeatureOptions>(ini.Section("features"));
  EXPECT_EQ(o.detector, DetectorKind::kSift);
  EXPECT_EQ(o.max_features, 500);
  EXPECT_EQ(o.bucket_cols, 8);
  EXPECT_EQ(o.bucket_rows, 2);
  EXPECT_NEAR(o.elevation_min_rad, DegToRad(-20), 1e-15);
  EXPECT_NEAR(o.elevation_max_rad, DegToRad(45), 1e-15);
  EXPECT_EQ(o.fast_threshold, 12);
  ini.ExpectAllConsumed();

  const auto defaults = config::LoadOptions<FeatureOptions>(
      config::IniFile::FromString("[f]\n", "empty.ini").Section("f"));
  EXPECT_EQ(defaults.detector, DetectorKind::kOrbUpright);

  for (const char* bad : {"[f]\ndetector = surf\n", "[f]\nmax_features = 0\n",
                          "[f]\nelevation_min_deg = 30\nelevation_max_deg = 10\n",
                          "[f]\nelevation_max_deg = 95\n", "[f]\nbucket_cols = 12xyz\n"}) {
    const auto file = config::IniFile::FromString(bad, "bad.ini");
    EXPECT_THROW(config::LoadOptions<FeatureOptions>(file.Section("f")), ConfigError) << bad;
  }
  FeatureOptions code;
  code.pyramid_scale = 1.0;
  EXPECT_THROW(FeatureExtractor{code}, ConfigError);
}

TEST(FeatureExtractor, BudgetDeterminismAndCoverage) {
  const cv::Mat pano = testing::PanoramaA();
  FeatureOptions o;
  o.max_features = 600;
  const SphericalView a = Extract(pano, o);
  const SphericalView b = Extract(pano, o);
  EXPECT_TRUE(a == b);
  EXPECT_LE(a.size(), 600u);
  EXPECT_GE(a.size(), 500u);
  EXPECT_EQ(a.descriptors().dims(), 32);
  EXPECT_EQ(a.detector(), DetectorKind::kOrbUpright);
  // Bucketing spreads the budget: every eighth of the azimuth circle gets
  // features, far more evenly than the strongest-first choice (1 x 1 grid),
  // which the chessboards' corners dominate.
  auto min_per_octant = [](const SphericalView& v) {
    std::vector<int> per_octant(8, 0);
    for (const auto& k : v.keypoints()) {
      EXPECT_GE(k.pixel.u, -0.5);
      EXPECT_LT(k.pixel.u, kPanoWidth - 0.5);
      ++per_octant[static_cast<size_t>(std::clamp(int((k.pixel.u + 0.5) / 128), 0, 7))];
    }
    return *std::min_element(per_octant.begin(), per_octant.end());
  };
  FeatureOptions single = o;
  single.bucket_cols = single.bucket_rows = 1;
  const SphericalView strongest = Extract(pano, single);
  EXPECT_EQ(strongest.size(), a.size());
  const int bucketed_min = min_per_octant(a);
  const int strongest_min = min_per_octant(strongest);
  EXPECT_GE(bucketed_min, 15);
  EXPECT_GE(bucketed_min, 2 * strongest_min) << bucketed_min << " vs " << strongest_min;
}

TEST(FeatureExtractor, ColourAndGreyGiveTheSameView) {
  const cv::Mat grey = testing::PanoramaB();
  cv::Mat bgr;
  cv::merge(std::vector<cv::Mat>{grey, grey, grey}, bgr);
  EXPECT_TRUE(Extract(grey) == Extract(bgr));
}

TEST(FeatureExtractor, BlankImageAndWrongSize) {
  const cv::Mat blank(kPanoHeight, kPanoWidth, CV_8UC1, cv::Scalar(77));
  EXPECT_TRUE(Extract(blank).empty());
  FeatureExtractor extractor{FeatureOptions{}};
  const cv::Mat small(100, 200, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(extractor.Extract(View(small), kCamera), DataError);
}

TEST(FeatureExtractor, ElevationMask) {
  FeatureOptions o;
  o.elevation_min_rad = DegToRad(-10);
  o.elevation_max_rad = DegToRad(30);
  const SphericalView view = Extract(testing::PanoramaA(), o);
  ASSERT_GT(view.size(), 100u);
  for (const auto& b : view.bearings()) {
    const double theta = std::asin(b.z());
    EXPECT_GE(theta, o.elevation_min_rad - 1e-12);
    EXPECT_LE(theta, o.elevation_max_rad + 1e-12);
  }
}

// Features on the seam are found and described like any others: shifting
// the panorama moves column 200 (the left chessboard) onto the seam, and the
// features there still match the unshifted ones. No feature appears twice.
TEST(FeatureExtractor, SeamFeaturesAreUniqueAndMatch) {
  const cv::Mat pano = testing::PanoramaA();
  const SphericalView ref = Extract(pano);
  constexpr int kShift = kPanoWidth - 200;
  const SphericalView half = Extract(testing::ShiftColumns(pano, kShift));
  // Uniqueness: no two keypoints of the same octave within 1 px (wrapped).
  for (const SphericalView* v : {&ref, &half}) {
    for (size_t i = 0; i < v->size(); ++i) {
      for (size_t j = i + 1; j < v->size(); ++j) {
        const auto& a = v->keypoints()[i];
        const auto& b = v->keypoints()[j];
        if (a.octave != b.octave) continue;
        double du = std::abs(a.pixel.u - b.pixel.u);
        du = std::min(du, kPanoWidth - du);
        ASSERT_GT(std::hypot(du, a.pixel.v - b.pixel.v), 1.0) << i << " " << j;
      }
    }
  }
  // Matched features within 20 columns of the seam in `half` are as often
  // correct as those elsewhere (repeated chessboard corners cause some
  // mismatches everywhere).
  const auto matches = MatchDescriptors(half.descriptors(), ref.descriptors(), MatchOptions{});
  int counts[2] = {0, 0}, correct[2] = {0, 0};
  for (const Match& m : matches) {
    const double u = half.keypoints()[m.query].pixel.u;
    const int at_seam = (u < 20 || u > kPanoWidth - 21) ? 1 : 0;
    ++counts[at_seam];
    const double du = std::remainder(u - ref.keypoints()[m.train].pixel.u - kShift, kPanoWidth);
    if (std::abs(du) < 1.5) ++correct[at_seam];
  }
  ASSERT_GE(counts[1], 20);
  ASSERT_GE(counts[0], 200);
  const double seam_rate = double(correct[1]) / counts[1];
  const double elsewhere_rate = double(correct[0]) / counts[0];
  EXPECT_GE(seam_rate, elsewhere_rate - 0.1) << correct[1] << "/" << counts[1] << " vs "
                                             << correct[0] << "/" << counts[0];
  EXPECT_GE(seam_rate, 0.8);
}

// The upright descriptor is not rotation invariant (it is computed at angle
// 0), ORB with orientation is. A 320 x 320 block of the panorama is rotated
// by 90 deg; keypoints are paired through the known rotation and the
// descriptor distances of the pairs compared.
TEST(FeatureExtractor, UprightDescriptorIsUpright) {
  const cv::Mat pano = testing::PanoramaA();
  const cv::Rect block(352, 0, 320, 320);
  cv::Mat rotated = pano.clone();
  cv::Mat turned;
  cv::rotate(pano(block), turned, cv::ROTATE_90_CLOCKWISE);
  turned.copyTo(rotated(block));

  auto median_pair_distance = [&](DetectorKind kind) {
    FeatureOptions o;
    o.detector = kind;
    const SphericalView a = Extract(pano, o);
    const SphericalView b = Extract(rotated, o);
    std::vector<int> distances;
    for (size_t i = 0; i < a.size(); ++i) {
      const auto& ka = a.keypoints()[i];
      if (ka.octave != 0) continue;
      const double x = ka.pixel.u - block.x, y = ka.pixel.v;
      if (x < 40 || x > 280 || y < 40 || y > 280) continue;
      // ROTATE_90_CLOCKWISE: (x, y) -> (H - 1 - y, x).
      const double xr = 319 - y + block.x, yr = x;
      for (size_t j = 0; j < b.size(); ++j) {
        const auto& kb = b.keypoints()[j];
        if (kb.octave == 0 && std::hypot(kb.pixel.u - xr, kb.pixel.v - yr) < 0.5) {
          distances.push_back(HammingDistance(a.descriptors().BinaryRow(i), b.descriptors().BinaryRow(j)));
          break;
        }
      }
    }
    EXPECT_GE(distances.size(), 20u) << DetectorKindName(kind);
    std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
    return distances.empty() ? -1 : distances[distances.size() / 2];
  };
  const int upright = median_pair_distance(DetectorKind::kOrbUpright);
  const int oriented = median_pair_distance(DetectorKind::kOrb);
  EXPECT_LT(oriented, 40) << "oriented ORB should describe a rotated patch alike";
  EXPECT_GT(upright, 80) << "upright ORB should change when the patch rotates";
}

}  // namespace
}  // namespace evermap::vision
