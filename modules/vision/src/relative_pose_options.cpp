// RelativePoseOptions from INI, validation, and status names.
#include <string>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/vision/relative_pose.h"

namespace evermap::vision {

using config::Range;

namespace {
const config::OptionTable<RelativePoseOptions>& PoseTable() {
  using O = RelativePoseOptions;
  static const config::OptionTable<O> table = {
      config::Choice("model", &O::model,
                     {{"planar", PoseModel::kPlanar}, {"general", PoseModel::kGeneral}}),
      config::Choice("general_solver", &O::general_solver,
                     {{"stewenius", GeneralPoseSolver::kStewenius},
                      {"nister", GeneralPoseSolver::kNister},
                      {"sevenpt", GeneralPoseSolver::kSevenPoint},
                      {"eightpt", GeneralPoseSolver::kEightPoint}}),
      config::Angle("inlier_threshold_deg", &O::inlier_threshold_rad, Range::OpenClosed(0, 30)),
      config::Integer("max_iterations", &O::max_iterations, Range::Closed(1, 1000000)),
      config::Number("confidence", &O::confidence, Range::Open(0, 1)),
      config::Integer("min_matches", &O::min_matches, Range::Closed(2, 1000000)),
      config::Integer("min_inliers", &O::min_inliers, Range::Closed(2, 1000000)),
      config::Number("min_inlier_ratio", &O::min_inlier_ratio, Range::Closed(0, 1)),
      config::Number("rotation_only_ratio", &O::rotation_only_ratio, Range::OpenClosed(0, 1)),
      config::Flag("refine", &O::refine),
      config::Integer("seed", &O::seed, Range::NonNegative()),
  };
  return table;
}
}  // namespace

RelativePoseOptions RelativePoseOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, PoseTable());
}

std::optional<std::string> RelativePoseOptions::Validate() const {
  return config::ValidateOptions(*this, PoseTable())
      .Check(min_inliers <= min_matches, "min_inliers", min_inliers, "must be <= min_matches")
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
