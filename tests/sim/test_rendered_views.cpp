// Vision on rendered views with known poses (issue 5, "Tests (known truth)"):
// panoramas of the simulated office rendered at known robot poses, with the
// world at different times (people, chairs, mugs moved), run through feature
// extraction, matching and the relative pose estimate (default options), and
// compared with the true relative yaw.
//
// Conventions (relative_pose.h): view A is the reference, B the query; the
// yaw is B's rotation relative to A, counter-clockwise positive, so for robot
// yaws psi_A, psi_B the truth is wrap(psi_B - psi_A) (the camera is mounted
// along the body +x axis, MountPose(pose, 0, 1.2)).
//
// The upright descriptor test of the issue already exists in
// tests/vision/test_features.cpp (FeatureExtractor.UprightDescriptorIsUpright),
// so it is not repeated here.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/footprint.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "test_files.h"

namespace evermap::sim {
namespace {

using vision::DegToRad;
using vision::EquirectCamera;
using vision::FeatureExtractor;
using vision::FeatureOptions;
using vision::Match;
using vision::MatchOptions;
using vision::PoseStatus;
using vision::RadToDeg;
using vision::RelativePose;
using vision::RelativePoseOptions;
using vision::SphericalView;
using vision::WrapToPi;

constexpr double kPi = std::numbers::pi;
constexpr double kMountHeight = 1.2;
constexpr double kRobotClearance = 0.3;

const World& Office() {
  static const World world =
      World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string());
  return world;
}

// The world at one time: its scene, renderer and robot-height footprint.
struct Snapshot {
  explicit Snapshot(Ticks t)
      : scene(Office().SceneAt(t)), renderer(scene), obstacles(Footprint(scene, 0.02, 1.3)) {}
  Scene scene;
  Renderer renderer;
  std::vector<Obstacle2D> obstacles;
};

// Robot pose (x, y, yaw) on the floor.
struct RobotPose {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

class RenderedViews : public ::testing::Test {
 protected:
  RenderedViews() : camera_(PanoramaOptions{}.Camera()), extractor_(FeatureOptions{}) {}

  SphericalView ViewAt(const Snapshot& snap, const RobotPose& pose) {
    const cv::Mat pano = snap.renderer.RenderPanorama(
        MountPose(Eigen::Vector3d(pose.xy.x(), pose.xy.y(), pose.yaw), 0.0, kMountHeight), camera_);
    EXPECT_EQ(pano.type(), CV_8UC3);
    const vision::ImageView image{pano.data, pano.cols, pano.rows, 3, pano.step[0]};
    return extractor_.Extract(image, camera_);
  }

  // A reference, B query; matches as MatchDescriptors(query, reference).
  static RelativePose Estimate(const SphericalView& a, const SphericalView& b, std::uint64_t seed) {
    const std::vector<Match> matches =
        MatchDescriptors(b.descriptors(), a.descriptors(), MatchOptions{});
    const RelativePoseOptions options;
    std::mt19937_64 rng(seed);
    return EstimateRelativePose(a, b, matches, options, rng);
  }

  // Anchor positions: the route nodes and the named places.
  static std::vector<Eigen::Vector2d> Anchors() {
    std::vector<Eigen::Vector2d> anchors;
    for (const RouteNode& n : Office().route()) anchors.push_back(n.xy);
    for (const Place& p : Office().places()) anchors.push_back(p.xy);
    return anchors;
  }

  static bool Free(const Snapshot& snap, const Eigen::Vector2d& xy) {
    const Eigen::Vector2d lo = Office().floor_min(), hi = Office().floor_max();
    if (xy.x() < lo.x() + kRobotClearance || xy.y() < lo.y() + kRobotClearance ||
        xy.x() > hi.x() - kRobotClearance || xy.y() > hi.y() - kRobotClearance) {
      return false;
    }
    return !FirstOverlap(snap.obstacles, xy, kRobotClearance).has_value();
  }

  // Whether the camera centres at a and b see each other (no wall between).
  static bool LineOfSight(const Snapshot& snap, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
    const double d = (b - a).norm();
    if (d < 1e-6) return true;
    Ray ray;
    ray.origin = Eigen::Vector3d(a.x(), a.y(), kMountHeight);
    ray.direction = Eigen::Vector3d(b.x() - a.x(), b.y() - a.y(), 0.0);
    const std::vector<RayHit> hits = snap.renderer.Cast({ray}, d + 1.0);
    return hits[0].range > d;
  }

  EquirectCamera camera_;
  FeatureExtractor extractor_;
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - 1);
  return v[k];
}

// Sign check of the convention on a pure rotation: same position and time,
// different robot yaws; the estimate must be B's yaw minus A's.
TEST_F(RenderedViews, PureRotationYawIsQueryMinusReference) {
  const Snapshot snap(ParseIsoUtc("2026-11-03T10:00"));
  const std::vector<Eigen::Vector2d> anchors = Anchors();
  ASSERT_FALSE(anchors.empty());
  const struct {
    size_t anchor;
    double yaw_a_deg, yaw_b_deg;
  } cases[] = {{0, 0.0, 37.3}, {1, 20.0, -100.4}, {2, -150.0, 25.1}, {3, 90.0, -89.7}};
  for (const auto& c : cases) {
    const Eigen::Vector2d xy = anchors[c.anchor % anchors.size()];
    const SphericalView a = ViewAt(snap, {xy, DegToRad(c.yaw_a_deg)});
    const SphericalView b = ViewAt(snap, {xy, DegToRad(c.yaw_b_deg)});
    const RelativePose p = Estimate(a, b, 7);
    ASSERT_TRUE(p.ok()) << vision::PoseStatusName(p.status) << " inliers " << p.inliers << " of "
                        << p.matches;
    EXPECT_EQ(p.status, PoseStatus::kRotationOnly) << vision::PoseStatusName(p.status);
    const double truth = WrapToPi(DegToRad(c.yaw_b_deg - c.yaw_a_deg));
    const double err = RadToDeg(WrapToPi(*p.yaw_rad - truth));
    std::cout << "[pure rotation] anchor " << c.anchor << " true " << RadToDeg(truth)
              << " deg, estimated " << RadToDeg(*p.yaw_rad) << " deg, error " << err << " deg, "
              << p.inliers << "/" << p.matches << " inliers\n";
    EXPECT_NEAR(err, 0.0, 0.2) << "anchor " << c.anchor;
  }
}

// Relative yaw -180..180 deg, baseline 0..1.5 m in a random direction, B a
// day (or a week and a day) later: median |yaw error| <= 1 deg, 95th
// percentile <= 3 deg, an estimate for >= 90 % of the pairs.
TEST_F(RenderedViews, YawErrorAcrossBaselinesAndTimes) {
  const Snapshot snap_a(ParseIsoUtc("2026-11-03T10:00"));   // Tuesday
  const Snapshot snap_b1(ParseIsoUtc("2026-11-04T15:00"));  // Wednesday
  const Snapshot snap_b2(ParseIsoUtc("2026-11-12T11:30"));  // Thursday, a week later
  const std::vector<Eigen::Vector2d> anchors = Anchors();
  ASSERT_FALSE(anchors.empty());

  constexpr int kPairs = 40;
  std::mt19937_64 rng(20261103);
  std::uniform_real_distribution<double> angle(-kPi, kPi), baseline(0.0, 1.5);

  std::vector<double> abs_errors_deg;
  int estimated = 0, rotation_only = 0, attempted = 0;
  std::ostringstream failures;
  for (int i = 0; i < kPairs; ++i) {
    const Snapshot& snap_b = (i % 2 == 0) ? snap_b1 : snap_b2;
    const Eigen::Vector2d xa = anchors[static_cast<size_t>(i) % anchors.size()];
    const double yaw_a = angle(rng);
    const double rel_yaw = angle(rng);
    std::optional<Eigen::Vector2d> xb;
    double dist = 0.0;
    for (int attempt = 0; attempt < 100 && !xb; ++attempt) {
      const double d = baseline(rng), dir = angle(rng);
      const Eigen::Vector2d cand = xa + d * Eigen::Vector2d(std::cos(dir), std::sin(dir));
      if (Free(snap_b, cand) && LineOfSight(snap_a, xa, cand) && LineOfSight(snap_b, xa, cand)) {
        xb = cand;
        dist = d;
      }
    }
    if (!xb) continue;  // no free spot near this anchor (not expected)
    ++attempted;
    const RobotPose pa{xa, yaw_a}, pb{*xb, WrapToPi(yaw_a + rel_yaw)};
    const SphericalView a = ViewAt(snap_a, pa);
    const SphericalView b = ViewAt(snap_b, pb);
    const RelativePose p = Estimate(a, b, 1000 + static_cast<std::uint64_t>(i));
    const double truth = WrapToPi(pb.yaw - pa.yaw);
    if (!p.ok()) {
      failures << "  pair " << i << ": " << vision::PoseStatusName(p.status) << ", baseline "
               << dist << " m, rel yaw " << RadToDeg(truth) << " deg, inliers " << p.inliers
               << " of " << p.matches << "\n";
      continue;
    }
    ++estimated;
    if (p.status == PoseStatus::kRotationOnly) ++rotation_only;
    const double err = RadToDeg(WrapToPi(*p.yaw_rad - truth));
    abs_errors_deg.push_back(std::abs(err));
    if (std::abs(err) > 3.0) {
      failures << "  pair " << i << ": yaw error " << err << " deg ("
               << vision::PoseStatusName(p.status) << "), baseline " << dist << " m, rel yaw "
               << RadToDeg(truth) << " deg, inliers " << p.inliers << " of " << p.matches << "\n";
    }
  }
  ASSERT_GE(attempted, kPairs * 9 / 10) << "could not place B in free space";
  const double rate = double(estimated) / attempted;
  const double median = Percentile(abs_errors_deg, 0.5);
  const double p95 = Percentile(abs_errors_deg, 0.95);
  std::cout << std::fixed << std::setprecision(3) << "[rendered views] pairs " << attempted
            << ", estimates " << estimated << " (rate " << rate << ", rotation-only "
            << rotation_only << "), median |yaw error| " << median << " deg, p95 " << p95
            << " deg, max " << Percentile(abs_errors_deg, 1.0) << " deg\n"
            << failures.str();
  std::cout.unsetf(std::ios_base::floatfield);
  std::cout << std::setprecision(6);
  RecordProperty("pairs", attempted);
  RecordProperty("estimate_rate", std::to_string(rate));
  RecordProperty("median_abs_yaw_error_deg", std::to_string(median));
  RecordProperty("p95_abs_yaw_error_deg", std::to_string(p95));
  EXPECT_GE(rate, 0.9);
  EXPECT_LE(median, 1.0);
  EXPECT_LE(p95, 3.0);
}

// Similarity S (inliers of the chosen model) falls as the baseline grows
// (same time, same robot yaw change at every baseline of an anchor).
TEST_F(RenderedViews, SimilarityFallsWithBaseline) {
  const Snapshot snap(ParseIsoUtc("2026-11-03T10:00"));
  const std::vector<Eigen::Vector2d> anchors = Anchors();
  const std::vector<double> baselines = {0.0, 0.5, 1.0, 1.5, 3.0};
  std::vector<double> sum(baselines.size(), 0.0);
  int used = 0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (size_t k = 0; k < anchors.size() && used < 6; ++k) {
    const Eigen::Vector2d xa = anchors[k];
    // A direction in which every baseline is free and visible from A.
    std::optional<Eigen::Vector2d> dir;
    for (int attempt = 0; attempt < 60 && !dir; ++attempt) {
      const double t = angle(rng);
      const Eigen::Vector2d u(std::cos(t), std::sin(t));
      bool ok = LineOfSight(snap, xa, xa + baselines.back() * u);
      for (double d : baselines) ok = ok && Free(snap, xa + d * u);
      if (ok) dir = u;
    }
    if (!dir) continue;
    ++used;
    const double yaw_a = angle(rng), yaw_b = angle(rng);
    const SphericalView a = ViewAt(snap, {xa, yaw_a});
    std::cout << "[similarity] anchor " << k << ":";
    for (size_t j = 0; j < baselines.size(); ++j) {
      const SphericalView b = ViewAt(snap, {xa + baselines[j] * *dir, yaw_b});
      const RelativePose p = Estimate(a, b, 99 + j);
      sum[j] += p.inliers;
      std::cout << " " << baselines[j] << " m: " << p.inliers;
    }
    std::cout << "\n";
  }
  ASSERT_GE(used, 3) << "too few anchors with 3 m of free space";
  std::vector<double> mean(baselines.size());
  std::cout << "[similarity] mean S over " << used << " anchors:";
  for (size_t j = 0; j < baselines.size(); ++j) {
    mean[j] = sum[j] / used;
    std::cout << " " << baselines[j] << " m: " << mean[j];
    RecordProperty("mean_S_" + std::to_string(static_cast<int>(baselines[j] * 10)) + "dm",
                   std::to_string(mean[j]));
  }
  std::cout << "\n";
  for (size_t j = 1; j < baselines.size(); ++j) {
    EXPECT_GT(mean[j - 1], mean[j]) << "baseline " << baselines[j - 1] << " vs " << baselines[j];
  }
}

}  // namespace
}  // namespace evermap::sim
