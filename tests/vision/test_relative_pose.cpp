// Relative pose on synthetic bearings at known R, t (relative_pose.h):
// planar and slightly non-planar motion, 0-50 % outliers, tiny baselines,
// rear-hemisphere bearings and degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include <Eigen/Geometry>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/relative_pose.h"

namespace evermap::vision {
namespace {

struct Scene {
  std::vector<Eigen::Vector3d> a, b;  // reference (A) and query (B) bearings
  Eigen::Matrix3d rotation;           // R_AB
  Eigen::Vector3d translation;        // B's centre in A (metres)
};

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

// Points 2-10 m away in random directions of A (only x < 0 if rear_only),
// seen from B with X_A = R X_B + t; bearings perturbed by `noise_rad`, a
// fraction of query bearings replaced by random directions.
Scene MakeScene(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, int n, double outliers,
                uint64_t seed, double noise_rad = DegToRad(0.05), bool rear_only = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> depth(2.0, 10.0), u01(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_rad);
  auto perturb = [&](Eigen::Vector3d f) {
    const Eigen::Vector3d axis = RandomUnit(rng);
    return (Eigen::AngleAxisd(noise(rng), axis) * f).normalized();
  };
  Scene s{{}, {}, r, t};
  while (static_cast<int>(s.a.size()) < n) {
    Eigen::Vector3d dir = RandomUnit(rng);
    if (std::abs(dir.z()) > 0.8) continue;  // a panorama's elevation band
    if (rear_only && dir.x() > -0.05) continue;
    const Eigen::Vector3d xa = depth(rng) * dir;
    const Eigen::Vector3d xb = r.transpose() * (xa - t);
    s.a.push_back(perturb(xa.normalized()));
    s.b.push_back(perturb(xb.normalized()));
  }
  const int n_out = static_cast<int>(std::lround(outliers * n));
  for (int k = 0; k < n_out; ++k) s.b[static_cast<size_t>(k) * n / n_out] = RandomUnit(rng);
  return s;
}

Eigen::Matrix3d RotZ(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double RotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return RadToDeg(Eigen::AngleAxisd(a.transpose() * b).angle());
}

double DirectionErrorDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return RadToDeg(std::atan2(a.normalized().cross(b.normalized()).norm(), a.normalized().dot(b.normalized())));
}

RelativePose Estimate(const Scene& s, PoseModel model, uint64_t seed = 7) {
  RelativePoseOptions o;
  o.model = model;
  std::mt19937_64 rng(seed);
  return EstimateRelativePose(s.a, s.b, o, rng);
}

// ---- planar and general models, 0-50 % outliers ---------------------------
class KnownPose : public ::testing::TestWithParam<std::tuple<PoseModel, double, double>> {};

TEST_P(KnownPose, RecoversRotationTranslationAndInliers) {
  const auto [model, outliers, yaw_deg] = GetParam();
  const Eigen::Vector3d t(0.8, -0.5, 0.0);
  const Scene s = MakeScene(RotZ(DegToRad(yaw_deg)), t, 300, outliers, 11);
  const RelativePose p = Estimate(s, model);
  ASSERT_EQ(p.status, PoseStatus::kOk) << PoseStatusName(p.status) << " pose " << p.pose_inliers
                                       << " rotation " << p.rotation_inliers;
  ASSERT_TRUE(p.rotation && p.translation && p.yaw_rad);
  EXPECT_NEAR(RadToDeg(WrapToPi(*p.yaw_rad - DegToRad(yaw_deg))), 0.0, 0.1);
  EXPECT_LT(RotationErrorDeg(*p.rotation, s.rotation), 0.15);
  EXPECT_LT(DirectionErrorDeg(*p.translation, t), 1.5) << p.translation->transpose();
  EXPECT_NEAR(p.translation->norm(), 1.0, 1e-9);
  const int true_inliers = 300 - static_cast<int>(std::lround(outliers * 300));
  EXPECT_GE(p.inliers, 0.95 * true_inliers);
  EXPECT_LE(p.inliers, true_inliers + 0.05 * 300) << "outliers taken as inliers";
  EXPECT_EQ(p.inliers, static_cast<int>(p.inlier_indices.size()));
  EXPECT_LT(RadToDeg(p.rms_error_rad), 0.2);
}

INSTANTIATE_TEST_SUITE_P(
    Outliers, KnownPose,
    ::testing::Combine(::testing::Values(PoseModel::kPlanar, PoseModel::kGeneral),
                       ::testing::Values(0.0, 0.2, 0.4, 0.5), ::testing::Values(-170.0, 35.0)));

TEST(RelativePose, PlanarModelToleratesSlightlyNonPlanarMotion) {
  // 0.5 deg of roll and pitch and a small vertical motion (uneven floor).
  const Eigen::Matrix3d r = RotZ(DegToRad(20)) *
                            Eigen::AngleAxisd(DegToRad(0.5), Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(DegToRad(0.5), Eigen::Vector3d::UnitY());
  const Eigen::Vector3d t(1.0, 0.3, 0.03);
  const Scene s = MakeScene(r, t, 300, 0.3, 5);
  const RelativePose planar = Estimate(s, PoseModel::kPlanar);
  ASSERT_EQ(planar.status, PoseStatus::kOk) << PoseStatusName(planar.status);
  EXPECT_NEAR(RadToDeg(WrapToPi(*planar.yaw_rad - DegToRad(20))), 0.0, 0.5);
  EXPECT_LT(DirectionErrorDeg(*planar.translation, t), 5.0);
  const RelativePose general = Estimate(s, PoseModel::kGeneral);
  ASSERT_EQ(general.status, PoseStatus::kOk) << PoseStatusName(general.status);
  EXPECT_LT(RotationErrorDeg(*general.rotation, r), 0.2);
  EXPECT_LT(DirectionErrorDeg(*general.translation, t), 2.0);
}

TEST(RelativePose, RearHemisphereBearings) {
  const Eigen::Vector3d t(-0.6, 0.4, 0.0);
  const Scene s = MakeScene(RotZ(DegToRad(-60)), t, 200, 0.2, 3, DegToRad(0.05), /*rear_only=*/true);
  for (const Eigen::Vector3d& f : s.a) ASSERT_LT(f.x(), 0.0);
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    const RelativePose p = Estimate(s, model);
    ASSERT_EQ(p.status, PoseStatus::kOk) << PoseModelName(model) << " " << PoseStatusName(p.status);
    EXPECT_NEAR(RadToDeg(WrapToPi(*p.yaw_rad - DegToRad(-60))), 0.0, 0.15) << PoseModelName(model);
    EXPECT_LT(DirectionErrorDeg(*p.translation, t), 2.0) << PoseModelName(model);
  }
}

TEST(RelativePose, TinyBaselineIsRotationOnly) {
  // 2 mm against points 2-10 m away: < 0.06 deg of parallax.
  const Scene s = MakeScene(RotZ(DegToRad(75)), Eigen::Vector3d(0.002, 0.001, 0), 300, 0.3, 9);
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    const RelativePose p = Estimate(s, model);
    ASSERT_EQ(p.status, PoseStatus::kRotationOnly) << PoseModelName(model) << " "
                                                   << PoseStatusName(p.status);
    EXPECT_TRUE(p.ok());
    EXPECT_FALSE(p.translation.has_value());
    EXPECT_NEAR(RadToDeg(WrapToPi(*p.yaw_rad - DegToRad(75))), 0.0, 0.05) << PoseModelName(model);
    EXPECT_GE(p.inliers, 0.95 * 210);
    EXPECT_GE(p.rotation_inliers, 0.95 * p.pose_inliers);
  }
}

TEST(RelativePose, LargeBaselineIsNotRotationOnly) {
  const Scene s = MakeScene(RotZ(DegToRad(75)), Eigen::Vector3d(0.5, 0.2, 0), 300, 0.3, 9);
  const RelativePose p = Estimate(s, PoseModel::kPlanar);
  EXPECT_EQ(p.status, PoseStatus::kOk);
  EXPECT_LT(p.rotation_inliers, 0.95 * p.pose_inliers);
}

TEST(RelativePose, DeterministicForAGivenSeed) {
  const Scene s = MakeScene(RotZ(1.0), Eigen::Vector3d(0.3, 0.9, 0), 300, 0.4, 4);
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    const RelativePose p1 = Estimate(s, model, 99);
    const RelativePose p2 = Estimate(s, model, 99);
    EXPECT_EQ(p1.inlier_indices, p2.inlier_indices);
    EXPECT_EQ(*p1.yaw_rad, *p2.yaw_rad);
    EXPECT_EQ(*p1.translation, *p2.translation);
  }
}

// ---- degenerate input: no made-up angle -----------------------------------
void ExpectNoEstimate(const RelativePose& p, PoseStatus status) {
  EXPECT_EQ(p.status, status) << PoseStatusName(p.status);
  EXPECT_FALSE(p.ok());
  EXPECT_FALSE(p.rotation.has_value());
  EXPECT_FALSE(p.translation.has_value());
  EXPECT_FALSE(p.yaw_rad.has_value());
}

TEST(RelativePose, TooFewCorrespondences) {
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    ExpectNoEstimate(Estimate(Scene{}, model), PoseStatus::kTooFewMatches);
    const Scene s = MakeScene(RotZ(0.3), Eigen::Vector3d(1, 0, 0), 9, 0.0, 1);
    ExpectNoEstimate(Estimate(s, model), PoseStatus::kTooFewMatches);
  }
}

TEST(RelativePose, CoincidentBearingsAreDegenerate) {
  Scene s;
  const Eigen::Vector3d f = Eigen::Vector3d(1, 0.2, 0.1).normalized();
  s.a.assign(100, f);
  s.b.assign(100, f);
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    ExpectNoEstimate(Estimate(s, model), PoseStatus::kDegenerate);
  }
  s.a[3] = Eigen::Vector3d(std::nan(""), 0, 0);
  ExpectNoEstimate(Estimate(s, PoseModel::kPlanar), PoseStatus::kDegenerate);
}

TEST(RelativePose, RandomCorrespondencesGiveNoEstimate) {
  std::mt19937_64 rng(21);
  Scene s;
  for (int k = 0; k < 100; ++k) {
    s.a.push_back(RandomUnit(rng));
    s.b.push_back(RandomUnit(rng));
  }
  for (PoseModel model : {PoseModel::kPlanar, PoseModel::kGeneral}) {
    RelativePoseOptions o;
    o.model = model;
    o.min_inliers = 10;
    std::mt19937_64 r(3);
    ExpectNoEstimate(EstimateRelativePose(s.a, s.b, o, r), PoseStatus::kTooFewInliers);
  }
}

TEST(RelativePose, PlanarMotionWithEveryBearingOnTheHorizonIsNotAPose) {
  // Bearings in the plane of motion carry no epipolar constraint for the
  // planar model; with parallax, no rotation explains them either.
  Scene s;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> az(-3.1, 3.1), depth(2, 4);
  const Eigen::Vector3d t(1.5, 0, 0);
  for (int k = 0; k < 100; ++k) {
    const double phi = az(rng);
    const Eigen::Vector3d xa = depth(rng) * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    s.a.push_back(xa.normalized());
    s.b.push_back((RotZ(0.4).transpose() * (xa - t)).normalized());
  }
  const RelativePose p = Estimate(s, PoseModel::kPlanar);
  EXPECT_NE(p.status, PoseStatus::kOk);
  EXPECT_NE(p.status, PoseStatus::kRotationOnly);
  EXPECT_FALSE(p.yaw_rad.has_value());
}

TEST(RelativePose, EmptyViewsHaveNoFeatures) {
  const SphericalView empty;
  std::mt19937_64 rng(1);
  ExpectNoEstimate(EstimateRelativePose(empty, empty, {}, RelativePoseOptions{}, rng),
                   PoseStatus::kNoFeatures);
}

// ---- options ----------------------------------------------------------------
TEST(RelativePoseOptions, FromConfig) {
  const auto ini = config::IniFile::FromString(
      "[pose]\nmodel = general\ngeneral_solver = nister\ninlier_threshold_deg = 2\n"
      "max_iterations = 50\nconfidence = 0.99\nmin_matches = 20\nmin_inliers = 12\n"
      "min_inlier_ratio = 0.5\nrotation_only_ratio = 0.9\nrefine = false\nseed = 5\n",
      "inline.ini");
  const auto o = config::LoadOptions<RelativePoseOptions>(ini.Section("pose"));
  EXPECT_EQ(o.model, PoseModel::kGeneral);
  EXPECT_EQ(o.general_solver, GeneralPoseSolver::kNister);
  EXPECT_NEAR(o.inlier_threshold_rad, DegToRad(2), 1e-12);
  EXPECT_EQ(o.max_iterations, 50);
  EXPECT_EQ(o.confidence, 0.99);
  EXPECT_EQ(o.min_matches, 20);
  EXPECT_EQ(o.min_inliers, 12);
  EXPECT_EQ(o.min_inlier_ratio, 0.5);
  EXPECT_EQ(o.rotation_only_ratio, 0.9);
  EXPECT_FALSE(o.refine);
  EXPECT_EQ(o.seed, 5u);
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
}

TEST(RelativePoseOptions, RejectsBadValues) {
  for (const char* text :
       {"model = spherical", "confidence = 1", "inlier_threshold_deg = 0", "max_iterations = 12xyz",
        "min_matches = 5\nmin_inliers = 8", "rotation_only_ratio = 1.5", "min_inlier_ratio = -0.1", "inlier_treshold_deg = 1"}) {
    SCOPED_TRACE(text);
    const auto ini = config::IniFile::FromString(std::string("[pose]\n") + text + "\n", "inline.ini");
    EXPECT_THROW(
        {
          config::LoadOptions<RelativePoseOptions>(ini.Section("pose"));
          ini.ExpectAllConsumed();
        },
        ConfigError);
  }
  RelativePoseOptions bad;
  bad.confidence = 1.5;
  std::mt19937_64 rng(1);
  const Scene s = MakeScene(RotZ(0.3), Eigen::Vector3d(1, 0, 0), 50, 0.0, 1);
  EXPECT_THROW(EstimateRelativePose(s.a, s.b, bad, rng), ConfigError);
}

}  // namespace
}  // namespace evermap::vision
