// Trajectory metrics on analytic paths: a circle of radius r has L = 2 pi r
// and B_E = 1/r^2, a straight line B_E = 0, whatever the sampling.
#include "evermap/navigation/trajectory_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace evermap::navigation {
namespace {

std::vector<Point2> Circle(double r, int n) {
  std::vector<Point2> p;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return p;
}

TEST(TrajectoryMetrics, CircleLengthAndBendingEnergy) {
  for (const double r : {0.5, 1.0, 3.0}) {
    const std::vector<Point2> c = Circle(r, 20000);
    EXPECT_NEAR(TrajectoryLength(c), 2 * std::numbers::pi * r, 1e-6 * r) << r;
    // Resampled at 5 cm: k = 2 asin(ds / 2r) / ds, within 0.1 % of 1/r here.
    EXPECT_NEAR(BendingEnergy(c), 1.0 / (r * r), 2e-3 / (r * r)) << r;
  }
}

TEST(TrajectoryMetrics, BendingEnergyDoesNotDependOnTheSamplingRate) {
  const double dense = BendingEnergy(Circle(2.0, 50000));
  const double sparse = BendingEnergy(Circle(2.0, 600));
  EXPECT_NEAR(dense, 0.25, 1e-3);
  EXPECT_NEAR(sparse, dense, 2e-3);
}

TEST(TrajectoryMetrics, StraightLineIsFlatAndRepeatedPosesAddNothing) {
  std::vector<Point2> line;
  for (int i = 0; i <= 100; ++i) {
    line.push_back({0.1 * i, 0.05 * i});
    if (i % 10 == 0) line.push_back(line.back());  // the robot stood still
  }
  EXPECT_NEAR(TrajectoryLength(line), std::hypot(10.0, 5.0), 1e-9);
  EXPECT_NEAR(BendingEnergy(line), 0.0, 1e-12);
  EXPECT_EQ(BendingEnergy(std::vector<Point2>{{0, 0}, {1, 0}}), 0.0);
  EXPECT_EQ(BendingEnergy(std::vector<Point2>{}), 0.0);
}

TEST(TrajectoryMetrics, ARightAngleTurnConcentratesItsCurvature) {
  // 1 m east then 1 m north: one sample turns by 90 deg, every other by 0.
  const std::vector<Point2> corner{{0, 0}, {1, 0}, {1, 1}};
  const std::vector<Point2> p = ResampleByArcLength(corner, 0.1);
  ASSERT_EQ(p.size(), 21u);
  const double k = (std::numbers::pi / 2) / 0.1;
  EXPECT_NEAR(BendingEnergy(corner, {0.1}), k * k / 19.0, 1e-6);
}

TEST(TrajectoryMetrics, ResamplingFollowsTheArcAndKeepsTheEnd) {
  const std::vector<Point2> path{{0, 0}, {0.33, 0}, {0.33, 0.33}};
  const std::vector<Point2> p = ResampleByArcLength(path, 0.1);
  // Every 0.1 m of arc from the start, then the end (0.06 m past 0.6 m).
  const std::vector<Point2> expected{{0, 0},       {0.1, 0},     {0.2, 0},     {0.3, 0},
                                     {0.33, 0.07}, {0.33, 0.17}, {0.33, 0.27}, {0.33, 0.33}};
  ASSERT_EQ(p.size(), expected.size());
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i].x, expected[i].x, 1e-9) << i;
    EXPECT_NEAR(p[i].y, expected[i].y, 1e-9) << i;
  }
  // 0.04 m past the last sample is less than half a step: the end is dropped.
  EXPECT_EQ(ResampleByArcLength(std::vector<Point2>{{0, 0}, {0.64, 0}}, 0.1).size(), 7u);
  EXPECT_THROW(ResampleByArcLength(path, 0.0), std::invalid_argument);
  EXPECT_THROW(ResampleByArcLength(path, NAN), std::invalid_argument);
}

TEST(TrajectoryMetrics, LateralDeviationFromAReferencePath) {
  const std::vector<Point2> reference{{0, 0}, {10, 0}};
  std::vector<Point2> offset;
  for (int i = 0; i <= 100; ++i) offset.push_back({0.1 * i, 0.2});
  LateralDeviation d = LateralDeviationFrom(offset, reference);
  EXPECT_NEAR(d.mean_m, 0.2, 1e-9);
  EXPECT_NEAR(d.max_m, 0.2, 1e-9);
  // A gentle sine wave of amplitude A about the line (slope <= 0.16, so
  // arc length and x nearly agree): mean |y| = 2A/pi, max A.
  const double amplitude = 0.05;
  std::vector<Point2> wave;
  for (int i = 0; i <= 100000; ++i) {
    const double x = 10.0 * i / 100000;
    wave.push_back({x, amplitude * std::sin(std::numbers::pi * x)});
  }
  d = LateralDeviationFrom(wave, reference, {0.001});
  EXPECT_NEAR(d.max_m, amplitude, 1e-5);
  EXPECT_NEAR(d.mean_m, 2 * amplitude / std::numbers::pi, 3e-4);
  EXPECT_THROW(LateralDeviationFrom(wave, {}), std::invalid_argument);
}

TEST(TrajectoryMetrics, OptionsValidate) {
  EXPECT_FALSE(MetricOptions{}.Validate().has_value());
  EXPECT_TRUE(MetricOptions{0.0}.Validate().has_value());
  EXPECT_TRUE(MetricOptions{-1.0}.Validate().has_value());
}

TEST(TrajectoryMetrics, PositionsOfPoses) {
  const std::vector<Pose2D> poses{{1, 2, 0.5}, {3, 4, -1}};
  EXPECT_EQ(Positions(poses), (std::vector<Point2>{{1, 2}, {3, 4}}));
}

}  // namespace
}  // namespace evermap::navigation
