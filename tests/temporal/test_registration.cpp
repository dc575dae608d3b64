// Planar ICP: recovers a 20 cm / 5 degree offset of a room scan.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/registration.h"

namespace evermap::temporal {
namespace {

// Points on the walls of an L-shaped 6 x 4 m room with a cupboard, 2 cm
// apart along the walls, at three heights, with 5 mm noise (seeded).
Cloud Room() {
  std::mt19937_64 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  Cloud c;
  auto wall = [&](Eigen::Vector2f a, Eigen::Vector2f b) {
    const int n = static_cast<int>((b - a).norm() / 0.02f);
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2f p = a + (b - a) * (static_cast<float>(i) / static_cast<float>(n));
      for (float z : {0.3f, 1.0f, 1.7f}) c.emplace_back(p.x() + noise(rng), p.y() + noise(rng), z);
    }
  };
  wall({-1, -2}, {5, -2});
  wall({5, -2}, {5, 0.5});
  wall({5, 0.5}, {3, 0.5});
  wall({3, 0.5}, {3, 2});
  wall({3, 2}, {-1, 2});
  wall({-1, 2}, {-1, -2});
  wall({1.5f, -1.0f}, {2.1f, -1.0f});  // cupboard
  wall({2.1f, -1.0f}, {2.1f, -0.6f});
  wall({2.1f, -0.6f}, {1.5f, -0.6f});
  return c;
}

TEST(Icp, RecoversTwentyCentimetresAndFiveDegrees) {
  const Cloud target = Room();
  const PointIndex index(VoxelDownsample(target, 0.05));
  const Pose2D truth{0.2, 0.0, 5.0 * std::numbers::pi / 180};
  // The robot really stood at `truth`: its scan is the room seen from there.
  const Cloud source = TransformCloud(target, Inverse(truth));
  RegistrationOptions o;
  const IcpResult r = AlignPlanar(index, source, Pose2D{}, o);
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.pose.x, truth.x, 0.01);
  EXPECT_NEAR(r.pose.y, truth.y, 0.01);
  EXPECT_NEAR(r.pose.yaw, truth.yaw, 0.3 * std::numbers::pi / 180);
  EXPECT_LT(r.rms_m, 0.03);
  EXPECT_GT(r.inlier_fraction, 0.9);
}

TEST(Icp, DiagonalOffsetAndNegativeTurnToo) {
  const Cloud target = Room();
  const PointIndex index(VoxelDownsample(target, 0.05));
  const Pose2D truth{-0.14, 0.14, -5.0 * std::numbers::pi / 180};
  const IcpResult r = AlignPlanar(index, TransformCloud(target, Inverse(truth)), Pose2D{}, {});
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.pose.x, truth.x, 0.01);
  EXPECT_NEAR(r.pose.y, truth.y, 0.01);
  EXPECT_NEAR(r.pose.yaw, truth.yaw, 0.3 * std::numbers::pi / 180);
}

TEST(Icp, RejectsAlignmentToAnUnrelatedCloud) {
  const PointIndex index(VoxelDownsample(Room(), 0.05));
  Cloud far;
  for (int i = 0; i < 500; ++i) far.emplace_back(40.0f + 0.01f * i, 40.0f, 1.0f);
  const IcpResult r = AlignPlanar(index, far, Pose2D{}, {});
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.reason, "too few inliers");
}

}  // namespace
}  // namespace evermap::temporal
