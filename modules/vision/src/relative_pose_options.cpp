// RelativePoseOptions from INI, validation, and status names.
#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/relative_pose.h"

namespace evermap::vision {

using config::Range;

namespace {
constexpr double kMaxThresholdDeg = 30.0;
}

RelativePoseOptions RelativePoseOptions::FromConfig(const config::IniSection& s) {
  RelativePoseOptions o;
  o.model = s.GetChoice("model", {"planar", "general"}, "planar") == "planar" ? PoseModel::kPlanar
                                                                              : PoseModel::kGeneral;
  const std::string solver =
      s.GetChoice("general_solver", {"stewenius", "nister", "sevenpt", "eightpt"}, "stewenius");
  o.general_solver = solver == "nister"    ? GeneralPoseSolver::kNister
                     : solver == "sevenpt" ? GeneralPoseSolver::kSevenPoint
                     : solver == "eightpt" ? GeneralPoseSolver::kEightPoint
                                           : GeneralPoseSolver::kStewenius;
  o.inlier_threshold_rad = s.GetAngleDeg("inlier_threshold_deg", RadToDeg(o.inlier_threshold_rad),
                                         Range::OpenClosed(0, kMaxThresholdDeg));
  o.max_iterations =
      static_cast<int>(s.GetInt("max_iterations", o.max_iterations, Range::Closed(1, 1000000)));
  o.confidence = s.GetDouble("confidence", o.confidence, Range::Open(0, 1));
  o.min_matches = static_cast<int>(s.GetInt("min_matches", o.min_matches, Range::Closed(2, 1000000)));
  o.min_inliers = static_cast<int>(s.GetInt("min_inliers", o.min_inliers, Range::Closed(2, 1000000)));
  o.min_inlier_ratio = s.GetDouble("min_inlier_ratio", o.min_inlier_ratio, Range::Closed(0, 1));
  o.rotation_only_ratio =
      s.GetDouble("rotation_only_ratio", o.rotation_only_ratio, Range::OpenClosed(0, 1));
  o.refine = s.GetBool("refine", o.refine);
  o.seed = static_cast<uint64_t>(s.GetInt("seed", static_cast<int64_t>(o.seed), Range::NonNegative()));
  return o;
}

std::optional<std::string> RelativePoseOptions::Validate() const {
  return config::Validator()
      .CheckRange("inlier_threshold_rad", inlier_threshold_rad,
                  Range::OpenClosed(0, DegToRad(kMaxThresholdDeg)))
      .CheckRange("max_iterations", max_iterations, Range::Closed(1, 1000000))
      .CheckRange("confidence", confidence, Range::Open(0, 1))
      .CheckRange("min_matches", min_matches, Range::Closed(2, 1000000))
      .CheckRange("min_inliers", min_inliers, Range::Closed(2, 1000000))
      .Check(min_inliers <= min_matches, "min_inliers", min_inliers, "must be <= min_matches")
      .CheckRange("min_inlier_ratio", min_inlier_ratio, Range::Closed(0, 1))
      .CheckRange("rotation_only_ratio", rotation_only_ratio, Range::OpenClosed(0, 1))
      .Error();
}

std::string_view PoseStatusName(PoseStatus status) {
  switch (status) {
    case PoseStatus::kOk:
      return "ok";
    case PoseStatus::kRotationOnly:
      return "rotation only";
    case PoseStatus::kNoFeatures:
      return "no features";
    case PoseStatus::kTooFewMatches:
      return "too few matches";
    case PoseStatus::kTooFewInliers:
      return "too few inliers";
    case PoseStatus::kDegenerate:
      return "degenerate";
  }
  return "unknown";
}

std::string_view PoseModelName(PoseModel model) {
  return model == PoseModel::kPlanar ? "planar" : "general";
}

}  // namespace evermap::vision
