// The local optimisation shared by the pose fitters (modules/vision/src/
// pose_refinement.h): Levenberg-Marquardt on both parameterisations from
// off-centre starts, across the +-pi wrap and near a half turn, the minimum
// support, and the refine-and-reselect loop's rules.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "evermap/vision/angles.h"
#include "pose_refinement.h"

namespace evermap::vision::internal {
namespace {

struct Bearings {
  std::vector<Eigen::Vector3d> a, b;
  Correspondences View() const { return {a, b}; }
};

// Noise-free bearings of points 2-10 m away with X_A = R X_B + t; the query
// bearings of every `outlier_every`-th point (0: none) replaced by random
// directions.
Bearings MakeBearings(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, int n, uint64_t seed,
                      int outlier_every = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> depth(2.0, 10.0);
  auto unit = [&] { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
  Bearings s;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d xa = depth(rng) * unit();
    s.a.push_back(xa.normalized());
    s.b.push_back((r.transpose() * (xa - t)).normalized());
    if (outlier_every > 0 && k % outlier_every == 0) s.b.back() = unit();
  }
  return s;
}

std::vector<uint32_t> AllBut(int n, int outlier_every) {
  std::vector<uint32_t> idx;
  for (int k = 0; k < n; ++k) {
    if (outlier_every == 0 || k % outlier_every != 0) idx.push_back(static_cast<uint32_t>(k));
  }
  return idx;
}

double AngleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

TEST(PoseRefinement, PlanarConvergesFromAnOffCentreStartOnTheGivenIndicesOnly) {
  const PlanarPose truth{DegToRad(35), DegToRad(-30)};
  const Bearings s = MakeBearings(truth.R(), 1.4 * truth.t(), 200, 3, /*outlier_every=*/3);
  const PlanarPose start{truth.yaw_rad + DegToRad(1), truth.alpha_rad + DegToRad(5)};
  const PlanarPose p = RefinePose(s.View(), AllBut(200, 3), start);
  EXPECT_NEAR(WrapToPi(p.yaw_rad - truth.yaw_rad), 0.0, 1e-8);
  EXPECT_NEAR(WrapToPi(p.alpha_rad - truth.alpha_rad), 0.0, 1e-8);
}

TEST(PoseRefinement, PlanarCrossesTheWrapAround) {
  // Truth just past -pi, start just short of +pi: both angles must cross.
  const PlanarPose truth{DegToRad(-179.9), DegToRad(-179.5)};
  const Bearings s = MakeBearings(truth.R(), truth.t(), 150, 5);
  const PlanarPose p = RefinePose(s.View(), AllBut(150, 0), {DegToRad(179.6), DegToRad(178.0)});
  EXPECT_NEAR(WrapToPi(p.yaw_rad - truth.yaw_rad), 0.0, 1e-8);
  EXPECT_NEAR(WrapToPi(p.alpha_rad - truth.alpha_rad), 0.0, 1e-8);
  for (double angle : {p.yaw_rad, p.alpha_rad}) {
    EXPECT_GE(angle, -std::numbers::pi);
    EXPECT_LT(angle, std::numbers::pi);
  }
}

TEST(PoseRefinement, GeneralConvergesNearAHalfTurn) {
  // A robot turned round on an uneven floor: rotation vector parameters have
  // no singularity there (Cayley parameters do).
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(DegToRad(179.5), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(DegToRad(1.0), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d t = Eigen::Vector3d(0.7, -0.6, 0.1).normalized();
  const Bearings s = MakeBearings(r, 2.0 * t, 200, 7, /*outlier_every=*/4);
  GeneralPose start;
  start.rotation =
      r *
      Eigen::AngleAxisd(DegToRad(1.5), Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  start.translation = (t + Eigen::Vector3d(0.05, 0.03, -0.04)).normalized();
  const GeneralPose p = RefinePose(s.View(), AllBut(200, 4), start);
  EXPECT_LT(Eigen::AngleAxisd(p.rotation.transpose() * r).angle(), 1e-8);
  EXPECT_LT(AngleBetween(p.translation, t), 1e-7);
  EXPECT_NEAR(p.translation.norm(), 1.0, 1e-12);
  EXPECT_NEAR((p.rotation.transpose() * p.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0,
              1e-12);
}

TEST(PoseRefinement, BelowDofPlusOneCorrespondencesThePoseIsUnchanged) {
  const Bearings s = MakeBearings(Eigen::Matrix3d::Identity(), Eigen::Vector3d::UnitX(), 10, 9);
  const PlanarPose planar{0.3, -0.2};
  const std::vector<uint32_t> two{0, 1}, three{0, 1, 2}, five{0, 1, 2, 3, 4}, six{0, 1, 2, 3, 4, 5};
  const PlanarPose p2 = RefinePose(s.View(), two, planar);
  EXPECT_EQ(p2.yaw_rad, planar.yaw_rad);
  EXPECT_EQ(p2.alpha_rad, planar.alpha_rad);
  EXPECT_NE(RefinePose(s.View(), three, planar).yaw_rad, planar.yaw_rad);

  GeneralPose general;
  general.rotation = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  general.translation = Eigen::Vector3d(0, 1, 0);
  const GeneralPose g5 = RefinePose(s.View(), five, general);
  EXPECT_EQ(g5.rotation, general.rotation);
  EXPECT_EQ(g5.translation, general.translation);
  EXPECT_NE(RefinePose(s.View(), six, general).rotation, general.rotation);
}

// ---- refine-and-reselect ----------------------------------------------------
std::vector<uint32_t> Range(uint32_t n) {
  std::vector<uint32_t> v(n);
  for (uint32_t k = 0; k < n; ++k) v[k] = k;
  return v;
}

TEST(RefineUntilSettled, AdoptsRefinementsUntilTheSetSettles) {
  // Model m selects m + 10 inliers up to 14: it grows, then settles at 4.
  int model = 0;
  std::vector<uint32_t> inliers = Range(10);
  int refines = 0;
  RefineUntilSettled(
      10, model, inliers,
      [&](int m, const std::vector<uint32_t>&) {
        ++refines;
        return std::optional<int>(std::min(m + 1, 4));
      },
      [](int m) { return Range(static_cast<uint32_t>(10 + m)); });
  EXPECT_EQ(model, 4);
  EXPECT_EQ(inliers, Range(14));
  EXPECT_EQ(refines, 5);  // 1, 2, 3, 4, then 4 again: the same set
}

TEST(RefineUntilSettled, RejectsARefinementThatLosesMoreThanTenPercent) {
  for (const uint32_t kept : {9u, 8u}) {
    const bool adopted = kept == 9u;  // 9 of 10 is not more than 10 % lost
    int model = 0;
    std::vector<uint32_t> inliers = Range(10);
    RefineUntilSettled(
        10, model, inliers,
        [](int m, const std::vector<uint32_t>&) { return std::optional(m + 1); },
        [&](int) { return Range(kept); });
    EXPECT_EQ(model, adopted ? 2 : 0) << kept;  // 9 of 10, then 9 of 9: settled
    EXPECT_EQ(inliers.size(), adopted ? 9u : 10u) << kept;
  }
}

TEST(RefineUntilSettled, StopsAtTheRoundCapOrWhenRefinementFails) {
  int model = 0;
  std::vector<uint32_t> inliers = Range(10);
  auto grow = [](int m, const std::vector<uint32_t>&) { return std::optional(m + 1); };
  auto select = [](int m) { return Range(static_cast<uint32_t>(10 + m)); };
  RefineUntilSettled(3, model, inliers, grow, select);
  EXPECT_EQ(model, 3);
  RefineUntilSettled(0, model, inliers, grow, select);
  EXPECT_EQ(model, 3);
  RefineUntilSettled(
      5, model, inliers, [](int, const std::vector<uint32_t>&) { return std::optional<int>(); },
      select);
  EXPECT_EQ(model, 3);
  EXPECT_EQ(inliers, Range(13));
}

}  // namespace
}  // namespace evermap::vision::internal
