// Relative pose between two spherical views from bearing correspondences:
// rotation R, translation direction t, yaw, inlier count (the similarity S of
// Dayoub et al.) and a status that says whether (and what) was estimated.
//
// Convention (OpenGV's, architecture.md frames): view A is the REFERENCE,
// view B the QUERY. A scene point X seen at X_A in A's camera frame and X_B in
// B's satisfies
//     X_A = R X_B + t,
// i.e. R maps bearings of B into A's frame (R = R_AB) and t is the position of
// B's centre in A's frame, known only as a direction (unit length). For a
// ground robot R = Rz(yaw): yaw is the rotation of B relative to A, counter-
// clockwise positive, the same angle as EstimateYaw() (yaw_histogram.h); a
// panorama circularly shifted right by dx columns is B after yaw = +2 pi dx / W.
// For a general R, yaw = atan2(R(1,0), R(0,0)).
//
// Inliers: a correspondence (a, b) is an inlier of a pose (R, t) when both
// bearings lie within `inlier_threshold` of their epipolar planes, i.e.
// max(|a.E b| / |E b|, |a.E b| / |E^T a|) <= sin(threshold) with E = [t]x R
// (rear-hemisphere bearings are fine: no image plane is involved). It is an
// inlier of a rotation R when angle(a, R b) <= threshold.
//
// Method (EstimateRelativePose):
//  1. Refuse early: kNoFeatures (an empty view), kTooFewMatches (< min_matches
//     correspondences), kDegenerate (fewer than min_inliers distinct bearing
//     directions, e.g. every match on one point).
//  2. Pose model, by `model`:
//     - planar (default, a ground robot: R = Rz(yaw), t in the xy plane): a
//       2-point minimal solver. With t = (cos a, sin a, 0) and b' = yaw - a,
//       E = [[0,0,sin a],[0,0,-cos a],[sin b', cos b', 0]], so each
//       correspondence gives one linear equation in x = (sin a, cos a,
//       sin b', cos b'): (a.x b.z, -a.y b.z, a.z b.x, a.z b.y) . x = 0. Two
//       correspondences leave a 2-D null space x = l u + m v; |x[0:2]| =
//       |x[2:4]| is a homogeneous quadratic in (l, m): at most two poses, the
//       sign of x only flips t. The twisted-pair ambiguity of E does not arise
//       (its rotation is not planar). Hypothesise-and-verify (RANSAC with the
//       adaptive iteration count for `confidence`, capped by max_iterations,
//       random samples from the caller's generator), then local optimisation:
//       Levenberg-Marquardt on (yaw, a) over the inliers' signed epipolar
//       residuals and re-selection of the inliers, until the set settles
//       (a refinement that loses > 10 % of the inliers is rejected).
//     - general: OpenGV's central relative pose RANSAC (CentralRelative-
//       PoseSacProblem with `general_solver`, threshold 1 - cos(threshold) on
//       OpenGV's reprojection score), then the same local optimisation over
//       R (rotation vector) and t (unit sphere), 5 DOF. (OpenGV's
//       optimize_nonlinear uses Cayley parameters, singular at 180 deg: near
//       it, i.e. a robot that turned round, it made fits worse.)
//     Cheirality is part of the inlier rule: a correspondence with more than
//     2 x threshold of parallax must triangulate in front of both centres;
//     the sign of t is the one with more inliers.
//  3. Rotation-only model (tiny baseline): planar: 1-point yaw hypotheses
//     (azimuth difference), refined in closed form (the yaw maximising
//     sum a . Rz b); general: OpenGV's RotationOnlySacProblem + rotationOnly.
//  4. Choice (the rotation-only rule): rotation-only wins when it explains
//     almost as many correspondences as the pose model,
//         inliers_rotation >= rotation_only_ratio * inliers_pose,
//     because a pose model has more freedom and always explains at least as
//     many; when translation is too small to show, both explain the same set
//     and t is noise. Status kRotationOnly then: R and yaw are set, t is not.
//  5. kTooFewInliers when the chosen model has fewer than min_inliers inliers
//     or fewer than min_inlier_ratio of the correspondences (the inlier count
//     is still reported, as the similarity of the two views);
//     kDegenerate when no non-degenerate sample produced a model (e.g. every
//     bearing on the horizon under planar motion). Only kOk and kRotationOnly
//     carry a rotation and a yaw; only kOk carries a translation.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "evermap/vision/matching.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

enum class PoseModel { kPlanar, kGeneral };
// OpenGV minimal solvers for the general model.
enum class GeneralPoseSolver { kStewenius, kNister, kSevenPoint, kEightPoint };

struct RelativePoseOptions {
  PoseModel model = PoseModel::kPlanar;                        // key model = planar | general
  GeneralPoseSolver general_solver = GeneralPoseSolver::kStewenius;  // key general_solver
  double inlier_threshold_rad = 0.017453292519943295;  // 1 deg (key inlier_threshold_deg)
  int max_iterations = 1000;  // RANSAC hypotheses at most
  double confidence = 0.999;  // probability of drawing one all-inlier sample, in (0, 1)
  int min_matches = 10;       // fewer correspondences: kTooFewMatches
  int min_inliers = 8;        // fewer inliers: kTooFewInliers
  // ... as is an inlier fraction below this: chance agreement among wrong
  // matches (unrelated views) reaches 15-20 % of them, true views far more.
  double min_inlier_ratio = 0.25;
  double rotation_only_ratio = 0.95;  // rotation-only rule (step 4), in (0, 1]
  bool refine = true;         // local optimisation after RANSAC
  uint64_t seed = 1;          // for callers to seed the generator they pass in

  // Keys: model, general_solver (stewenius | nister | sevenpt | eightpt),
  // inlier_threshold_deg, max_iterations, confidence, min_matches,
  // min_inliers, min_inlier_ratio, rotation_only_ratio, refine, seed; all
  // optional.
  static RelativePoseOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class PoseStatus {
  kOk,             // rotation and translation direction
  kRotationOnly,   // rotation only: the baseline is too small to show
  kNoFeatures,     // a view has no features (blank or uniform image)
  kTooFewMatches,  // fewer than min_matches correspondences
  kTooFewInliers,  // no model with min_inliers / min_inlier_ratio support
  kDegenerate,     // no usable minimal sample (coincident or ill-placed bearings)
};
std::string_view PoseStatusName(PoseStatus status);
std::string_view PoseModelName(PoseModel model);

struct RelativePose {
  PoseStatus status = PoseStatus::kTooFewMatches;
  std::optional<Eigen::Matrix3d> rotation;     // R = R_AB; kOk and kRotationOnly
  std::optional<Eigen::Vector3d> translation;  // unit t (B's centre in A); kOk only
  std::optional<double> yaw_rad;               // [-pi, pi); kOk and kRotationOnly
  int matches = 0;                     // correspondences given
  int inliers = 0;                     // support of the chosen model (similarity S)
  int pose_inliers = 0;                // support of the pose model (0 if none)
  int rotation_inliers = 0;            // support of the rotation-only model (0 if none)
  std::vector<uint32_t> inlier_indices;  // into the correspondences, ascending
  double rms_error_rad = 0.0;          // RMS inlier error (rule of the chosen model)
  int iterations = 0;                  // pose-model RANSAC hypotheses drawn
  bool ok() const { return status == PoseStatus::kOk || status == PoseStatus::kRotationOnly; }
};

// Correspondence k is (reference_bearings[k], query_bearings[k]), unit
// vectors in A's and B's camera frames. Preconditions (asserted): equal
// lengths. ConfigError if the options are invalid. Deterministic for a given
// generator state.
RelativePose EstimateRelativePose(std::span<const Eigen::Vector3d> reference_bearings,
                                  std::span<const Eigen::Vector3d> query_bearings,
                                  const RelativePoseOptions& options, std::mt19937_64& rng);

// From matches as returned by MatchDescriptors(query.descriptors(),
// reference.descriptors(), ...): Match::query indexes `query` (view B),
// Match::train indexes `reference` (view A); inlier_indices index `matches`.
RelativePose EstimateRelativePose(const SphericalView& reference, const SphericalView& query,
                                  std::span<const Match> matches,
                                  const RelativePoseOptions& options, std::mt19937_64& rng);

}  // namespace evermap::vision
