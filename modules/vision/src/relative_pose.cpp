// EstimateRelativePose: refusals, model fitting and the rotation-only rule
// (relative_pose.h, steps 1, 4 and 5).
#include "evermap/vision/relative_pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "evermap/core/options.h"
#include "pose_models.h"

namespace evermap::vision {
namespace {

using internal::Correspondences;
using internal::ModelFit;

// Directions at least `threshold` apart from each other, counted up to `enough`.
int DistinctDirections(std::span<const Eigen::Vector3d> bearings, double threshold_rad, int enough) {
  const double max_cos = std::cos(threshold_rad);
  std::vector<Eigen::Vector3d> seen;
  for (const Eigen::Vector3d& f : bearings) {
    bool is_new = true;
    for (const Eigen::Vector3d& s : seen) {
      if (f.dot(s) >= max_cos) {
        is_new = false;
        break;
      }
    }
    if (is_new) seen.push_back(f);
    if (static_cast<int>(seen.size()) >= enough) break;
  }
  return static_cast<int>(seen.size());
}

double YawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

}  // namespace

RelativePose EstimateRelativePose(std::span<const Eigen::Vector3d> reference_bearings,
                                  std::span<const Eigen::Vector3d> query_bearings,
                                  const RelativePoseOptions& options, std::mt19937_64& rng) {
  assert(reference_bearings.size() == query_bearings.size());
  config::ThrowIfInvalid(options, "relative pose options");
  RelativePose result;
  result.matches = static_cast<int>(reference_bearings.size());
  if (result.matches < options.min_matches) {
    result.status = PoseStatus::kTooFewMatches;
    return result;
  }
  for (size_t k = 0; k < reference_bearings.size(); ++k) {
    if (!reference_bearings[k].allFinite() || !query_bearings[k].allFinite()) {
      result.status = PoseStatus::kDegenerate;
      return result;
    }
  }
  const double thr = options.inlier_threshold_rad;
  if (DistinctDirections(reference_bearings, thr, options.min_inliers) < options.min_inliers ||
      DistinctDirections(query_bearings, thr, options.min_inliers) < options.min_inliers) {
    result.status = PoseStatus::kDegenerate;
    return result;
  }

  const Correspondences c{reference_bearings, query_bearings};
  const bool planar = options.model == PoseModel::kPlanar;
  const ModelFit pose =
      planar ? internal::FitPlanarPose(c, options, rng) : internal::FitGeneralPose(c, options, rng);
  const ModelFit rotation = planar ? internal::FitPlanarRotation(c, options, rng)
                                   : internal::FitGeneralRotation(c, options, rng);
  result.iterations = pose.iterations;
  result.pose_inliers = pose.found ? static_cast<int>(pose.inliers.size()) : 0;
  result.rotation_inliers = rotation.found ? static_cast<int>(rotation.inliers.size()) : 0;
  if (!pose.found && !rotation.found) {
    result.status = PoseStatus::kDegenerate;
    return result;
  }

  // The rotation-only rule: fewer parameters, (almost) the same support.
  const bool rotation_only =
      rotation.found &&
      result.rotation_inliers >= options.rotation_only_ratio * result.pose_inliers;
  const ModelFit& chosen = rotation_only ? rotation : pose;
  result.inliers = static_cast<int>(chosen.inliers.size());
  const double required =
      std::max<double>(options.min_inliers, options.min_inlier_ratio * result.matches);
  if (result.inliers < required) {
    result.status = PoseStatus::kTooFewInliers;
    result.inliers = std::max(result.pose_inliers, result.rotation_inliers);
    return result;
  }
  result.status = rotation_only ? PoseStatus::kRotationOnly : PoseStatus::kOk;
  result.rotation = chosen.rotation;
  result.yaw_rad = YawOf(chosen.rotation);
  if (!rotation_only) result.translation = chosen.translation;
  result.inlier_indices = chosen.inliers;
  result.rms_error_rad =
      rotation_only ? internal::RotationRmsError(c, chosen.rotation, chosen.inliers)
                    : internal::PoseRmsError(c, chosen.rotation, chosen.translation, chosen.inliers);
  return result;
}

RelativePose EstimateRelativePose(const SphericalView& reference, const SphericalView& query,
                                  std::span<const Match> matches,
                                  const RelativePoseOptions& options, std::mt19937_64& rng) {
  if (reference.empty() || query.empty()) {
    config::ThrowIfInvalid(options, "relative pose options");
    RelativePose result;
    result.status = PoseStatus::kNoFeatures;
    result.matches = static_cast<int>(matches.size());
    return result;
  }
  std::vector<Eigen::Vector3d> a, b;
  a.reserve(matches.size());
  b.reserve(matches.size());
  for (const Match& m : matches) {
    assert(m.train < reference.size() && m.query < query.size());
    a.push_back(reference.bearings()[m.train]);
    b.push_back(query.bearings()[m.query]);
  }
  return EstimateRelativePose(a, b, options, rng);
}

}  // namespace evermap::vision
