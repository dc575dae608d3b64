// Planar poses and angle wrapping (evermap/core/pose2d.h, angles.h) against
// values worked out by hand.
#include "evermap/core/pose2d.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"

namespace evermap {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapToPi, HalfOpenRange) {
  EXPECT_DOUBLE_EQ(WrapToPi(0.25), 0.25);
  EXPECT_DOUBLE_EQ(WrapToPi(-0.25), -0.25);
  EXPECT_NEAR(WrapToPi(kPi + 0.25), -kPi + 0.25, 1e-12);
  EXPECT_NEAR(WrapToPi(-kPi - 0.25), kPi - 0.25, 1e-12);
  EXPECT_NEAR(WrapToPi(7 * 2 * kPi + 1.0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(WrapToPi(kPi), -kPi);  // +pi folds onto -pi
  EXPECT_DOUBLE_EQ(WrapToPi(-kPi), -kPi);
  for (double a = -50.0; a <= 50.0; a += 0.37) {
    const double w = WrapToPi(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-12);
  }
}

TEST(Pose2D, ComposeKnownValues) {
  // b = (1, 0, 0) in the frame of a robot at (2, 3) facing +y.
  const Pose2D c = Compose({2.0, 3.0, kPi / 2}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(c.x, 2.0, 1e-12);
  EXPECT_NEAR(c.y, 4.0, 1e-12);
  EXPECT_NEAR(c.yaw, kPi / 2, 1e-12);
  // Yaws add and wrap: 3/4 pi + 1/2 pi = 5/4 pi -> -3/4 pi.
  EXPECT_NEAR(Compose({0, 0, 0.75 * kPi}, {0, 0, 0.5 * kPi}).yaw, -0.75 * kPi, 1e-12);
}

TEST(Pose2D, InverseAndBetween) {
  const Pose2D a{1.0, 2.0, 0.7}, b{-0.5, 0.3, -1.2};
  const Pose2D id = Compose(a, Inverse(a));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
  const Pose2D back = Compose(a, Between(a, b));
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.yaw, b.yaw, 1e-12);
  // b seen from a, by hand: rotate (b - a) by -0.7.
  const double dx = b.x - a.x, dy = b.y - a.y;
  const Pose2D rel = Between(a, b);
  EXPECT_NEAR(rel.x, std::cos(0.7) * dx + std::sin(0.7) * dy, 1e-12);
  EXPECT_NEAR(rel.y, -std::sin(0.7) * dx + std::cos(0.7) * dy, 1e-12);
  EXPECT_NEAR(rel.yaw, -1.9, 1e-12);
  EXPECT_DOUBLE_EQ(Distance(a, b), std::hypot(dx, dy));
}

TEST(Pose2D, BinaryRoundTripAndNonFiniteIsAnError) {
  const Pose2D p{1.5, -2.25, 0.7};
  ByteWriter w;
  WritePose2D(w, p);
  w.F64(0.0);
  w.F64(std::numeric_limits<double>::infinity());
  w.F64(0.0);
  const auto bytes = w.Take();
  EXPECT_EQ(bytes.size(), 6 * sizeof(double));
  ByteReader r(bytes, "poses");
  EXPECT_EQ(ReadPose2D(r, "pose"), p);
  try {
    ReadPose2D(r, "place pose");
    FAIL() << "an infinite y was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("place pose y is not finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evermap
