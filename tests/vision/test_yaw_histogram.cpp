#include "evermap/vision/yaw_histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/vision/angles.h"

namespace evermap::vision {
namespace {

// `n_true` votes at `yaw_deg` with +-noise_deg uniform noise, plus `n_out`
// uniform outliers; fixed seed.
std::vector<double> Votes(double yaw_deg, int n_true, double noise_deg, int n_out, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-noise_deg, noise_deg), any(-180, 180);
  std::vector<double> d;
  for (int i = 0; i < n_true; ++i) d.push_back(DegToRad(yaw_deg + noise(rng)));
  for (int i = 0; i < n_out; ++i) d.push_back(DegToRad(any(rng)));
  std::shuffle(d.begin(), d.end(), rng);
  return d;
}

TEST(YawHistogram, FindsThePeakAmongOutliers) {
  for (double yaw : {0.0, 12.3, -97.6, 2.5, 177.0}) {
    const auto est = EstimateYawFromAzimuthDifferences(Votes(yaw, 100, 0.5, 300, 1), {});
    ASSERT_TRUE(est.ok()) << yaw << " " << YawStatusName(est.status);
    EXPECT_NEAR(RadToDeg(WrapToPi(*est.yaw_rad - DegToRad(yaw))), 0.0, 0.3) << yaw;
    EXPECT_GE(est.inliers, 100);
    EXPECT_EQ(est.matches, 400);
  }
}

TEST(YawHistogram, PeakOnTheSeamIsNotSplit) {
  // Votes straddle +-180 deg: half near +179.8, half near -179.8 (wrapped).
  std::vector<double> d;
  for (int i = 0; i < 40; ++i) d.push_back(DegToRad(i % 2 ? 179.8 : -179.8));
  const auto est = EstimateYawFromAzimuthDifferences(d, {});
  ASSERT_TRUE(est.ok());
  EXPECT_NEAR(std::abs(RadToDeg(*est.yaw_rad)), 180.0, 1e-9);
  EXPECT_EQ(est.inliers, 40);
  // Differences given outside [-pi, pi) are wrapped first.
  const auto wrapped =
      EstimateYawFromAzimuthDifferences(std::vector<double>(20, DegToRad(10 + 720)), {});
  ASSERT_TRUE(wrapped.ok());
  EXPECT_NEAR(RadToDeg(*wrapped.yaw_rad), 10.0, 1e-9);
}

TEST(YawHistogram, RefinementUsesTheCircularMean) {
  // Exact votes at 30 deg and a symmetric pair within tolerance: mean stays 30.
  std::vector<double> d(30, DegToRad(30));
  d.push_back(DegToRad(31));
  d.push_back(DegToRad(29));
  const auto est = EstimateYawFromAzimuthDifferences(d, {});
  ASSERT_TRUE(est.ok());
  EXPECT_NEAR(RadToDeg(*est.yaw_rad), 30.0, 1e-9);
  EXPECT_EQ(est.inliers, 32);
}

TEST(YawHistogram, NoEstimateForDegenerateInput) {
  YawHistogramOptions o;
  EXPECT_EQ(EstimateYawFromAzimuthDifferences({}, o).status, YawStatus::kTooFewMatches);
  const auto few = EstimateYawFromAzimuthDifferences(std::vector<double>(9, 0.1), o);
  EXPECT_EQ(few.status, YawStatus::kTooFewMatches);
  EXPECT_FALSE(few.yaw_rad.has_value());
  // Uniform votes: no peak with enough support.
  const auto uniform = EstimateYawFromAzimuthDifferences(Votes(0, 0, 0, 60, 2), o);
  EXPECT_FALSE(uniform.ok());
  EXPECT_FALSE(uniform.yaw_rad.has_value());
  // Two equal, separate peaks (e.g. a periodic scene): ambiguous.
  std::vector<double> two = Votes(20, 30, 0.2, 0, 3);
  const std::vector<double> other = Votes(-100, 30, 0.2, 0, 4);
  two.insert(two.end(), other.begin(), other.end());
  const auto amb = EstimateYawFromAzimuthDifferences(two, o);
  EXPECT_EQ(amb.status, YawStatus::kAmbiguous);
  EXPECT_FALSE(amb.yaw_rad.has_value());
  EXPECT_NEAR(amb.peak_ratio, 1.0, 1e-9);
  // A clearly stronger peak wins.
  std::vector<double> strong = Votes(20, 60, 0.2, 0, 5);
  strong.insert(strong.end(), other.begin(), other.end());
  const auto win = EstimateYawFromAzimuthDifferences(strong, o);
  ASSERT_TRUE(win.ok());
  EXPECT_NEAR(RadToDeg(*win.yaw_rad), 20.0, 0.2);
  EXPECT_NEAR(win.peak_ratio, 2.0, 1e-9);
}

TEST(YawHistogram, OptionsFromConfig) {
  const auto ini = config::IniFile::FromString(
      "[yaw]\nbins = 36\nmin_matches = 20\nmin_inliers = 12\nmin_peak_ratio = 2\n"
      "inlier_tolerance_deg = 1\nrefine_iterations = 5\n",
      "yaw.ini");
  const auto o = config::LoadOptions<YawHistogramOptions>(ini.Section("yaw"));
  EXPECT_EQ(o.bins, 36);
  EXPECT_EQ(o.min_matches, 20);
  EXPECT_EQ(o.min_inliers, 12);
  EXPECT_DOUBLE_EQ(o.min_peak_ratio, 2.0);
  EXPECT_NEAR(o.inlier_tolerance_rad, DegToRad(1), 1e-15);
  EXPECT_EQ(o.refine_iterations, 5);
  const auto bad = config::IniFile::FromString("[yaw]\nmin_matches = 5\nmin_inliers = 8\n", "b.ini");
  EXPECT_THROW(config::LoadOptions<YawHistogramOptions>(bad.Section("yaw")), ConfigError);
}

}  // namespace
}  // namespace evermap::vision
