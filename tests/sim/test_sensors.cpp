// Range sensors and the navigation interface against analytic distances in
// a box-shaped room.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>

#include "evermap/core/error.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/range_sensors.h"
#include "evermap/sim/renderer.h"

namespace evermap::sim {
namespace {

// A 10 m x 6 m room: inner faces at x = 0, x = 10, y = 0, y = 6.
Scene Room() {
  Scene scene;
  auto wall = [&](double cx, double cy, double hx, double hy) {
    Box b;
    b.centre = {cx, cy, 1.4};
    b.half_size = {hx, hy, 1.4};
    b.material.texture = Texture::kPaint;
    b.object_id = 1;
    scene.boxes.push_back(b);
  };
  wall(-0.1, 3.0, 0.1, 3.2);
  wall(10.1, 3.0, 0.1, 3.2);
  wall(5.0, -0.1, 5.2, 0.1);
  wall(5.0, 6.1, 5.2, 0.1);
  return scene;
}

SonarOptions ExactSonar() {
  SonarOptions o;
  o.noise_std_m = 0.0;
  o.noise_std_fraction = 0.0;
  o.max_range_m = 8.0;
  return o;
}

TEST(Sonar, RingHasThePioneerLayout) {
  const auto ring = SonarRing(SonarOptions{});
  ASSERT_EQ(ring.size(), 16u);
  EXPECT_NEAR(ring[0].yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(ring[7].yaw, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(ring[11].yaw, -170 * std::numbers::pi / 180, 1e-12);
}

TEST(Sonar, RangesMatchTheWallDistances) {
  const Renderer renderer(Room());
  const SonarOptions o = ExactSonar();
  const auto ring = SonarRing(o);
  std::mt19937_64 rng(1);
  const Pose2 pose(4.0, 2.5, 0.0);
  const auto ranges = SenseSonar(renderer, pose, o, rng);
  ASSERT_EQ(ranges.size(), 16u);
  // Sonar 0 looks left (+y): wall at y = 6. Sonar 7 looks right: wall at y = 0.
  EXPECT_NEAR(ranges[0], 6.0 - (2.5 + ring[0].position.y()), 1e-3);
  EXPECT_NEAR(ranges[7], (2.5 + ring[7].position.y()) - 0.0, 1e-3);
  // Sonars 3 and 4 (+-10 deg): the cone (+-15 deg) contains the wall normal,
  // so the first echo is within 0.1 % of the perpendicular distance.
  for (int i : {3, 4}) {
    const double perpendicular = 10.0 - (4.0 + ring[i].position.x());
    EXPECT_NEAR(ranges[i], perpendicular, 0.002 * perpendicular + 1e-3) << i;
  }
  // Rear sonar 11 (-170 deg) towards x = 0.
  const double rear = 4.0 + ring[11].position.x();
  EXPECT_NEAR(ranges[11], rear, 0.002 * rear + 1e-3);
}

TEST(Sonar, NoEchoReportsMaxRange) {
  const Renderer renderer(Scene{});
  std::mt19937_64 rng(1);
  const auto ranges = SenseSonar(renderer, {0, 0, 0}, SonarOptions{}, rng);
  for (double r : ranges) EXPECT_EQ(r, SonarOptions{}.max_range_m);
}

TEST(Sonar, NoiseHasTheConfiguredSpread) {
  const Renderer renderer(Room());
  SonarOptions o = ExactSonar();
  o.noise_std_m = 0.02;
  std::mt19937_64 rng(7);
  const auto ring = SonarRing(o);
  const double truth = 6.0 - (2.5 + ring[0].position.y());
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double e = SenseSonar(renderer, {4.0, 2.5, 0.0}, o, rng)[0] - truth;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.002);
}

// Issue 18 row 8: the range sensors refuse a robot far outside the world.
TEST(Sonar, RobotPosesOutsideTheWorldAreDataErrors) {
  const Renderer renderer(Room());
  std::mt19937_64 rng(1);
  for (const Pose2& pose : {Pose2(1e20, 4.5, 0.0), Pose2(4.0, -2000.0, 0.0), Pose2(4.0, 2.5, std::nan(""))}) {
    try {
      SenseSonar(renderer, pose, ExactSonar(), rng);
      ADD_FAILURE() << "no error for " << pose.transpose();
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("sonar: robot pose"), std::string::npos) << e.what();
    }
    try {
      SenseLaser(renderer, pose, LaserOptions{}, rng);
      ADD_FAILURE() << "no error for " << pose.transpose();
    } catch (const DataError& e) {
      EXPECT_NE(std::string(e.what()).find("laser: robot pose"), std::string::npos) << e.what();
    }
  }
}

TEST(Laser, RangesMatchObliqueWallDistances) {
  const Renderer renderer(Room());
  LaserOptions o;
  o.enabled = true;
  o.noise_std_m = 0.0;
  o.rays = 181;
  std::mt19937_64 rng(1);
  const Pose2 pose(3.0, 2.0, 0.3);
  const auto ranges = SenseLaser(renderer, pose, o, rng);
  ASSERT_EQ(ranges.size(), 181u);
  const double ox = pose.x() + o.mount_x_m * std::cos(pose.z());
  const double oy = pose.y() + o.mount_x_m * std::sin(pose.z());
  for (int i = 0; i < 181; i += 15) {
    const double a = pose.z() - std::numbers::pi / 2 + std::numbers::pi * i / 180;
    const double c = std::cos(a), s = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    if (c > 1e-9) best = std::min(best, (10.0 - ox) / c);
    if (c < -1e-9) best = std::min(best, -ox / c);
    if (s > 1e-9) best = std::min(best, (6.0 - oy) / s);
    if (s < -1e-9) best = std::min(best, -oy / s);
    EXPECT_NEAR(ranges[i], best, 1e-3) << i;
  }
}

TEST(MountPose, PlacesTheSensorOnTheRobot) {
  const Eigen::Isometry3d p = MountPose({1.0, 2.0, std::numbers::pi / 2}, 0.5, 1.2);
  EXPECT_NEAR(p.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(p.translation().y(), 2.5, 1e-12);
  EXPECT_NEAR(p.translation().z(), 1.2, 1e-12);
  const Eigen::Vector3d forward = p.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(forward.y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace evermap::sim
