// General (5-DOF) pose and 3-DOF rotation fitters on OpenGV (relative_pose.h,
// step 2 "general" and step 3).
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/relative_pose/CentralRelativePoseSacProblem.hpp>
#include <opengv/sac_problems/relative_pose/RotationOnlySacProblem.hpp>

#include "pose_models.h"
#include "pose_refinement.h"

namespace evermap::vision::internal {
namespace {

using opengv::sac_problems::relative_pose::CentralRelativePoseSacProblem;
using opengv::sac_problems::relative_pose::RotationOnlySacProblem;

// Refine-and-reselect rounds at most (a 5-DOF round costs more than a planar one).
constexpr int kPoseRefineRounds = 5;
constexpr int kRotationRefineRounds = 10;

// The adapter holds references to the bearing vectors, so they live beside
// it. It is a plain member, not heap-allocated: OpenGV's classes carry
// Eigen's aligned operator new/delete as compiled into libopengv (C++11),
// which a C++17 translation unit does not use for `new`, so a heap
// adapter would be allocated and freed by different allocators.
struct Adapter {
  explicit Adapter(const Correspondences& c)
      : a(c.a.begin(), c.a.end()), b(c.b.begin(), c.b.end()), adapter(a, b) {}
  opengv::bearingVectors_t a, b;
  opengv::relative_pose::CentralRelativeAdapter adapter;
};

// OpenGV seeds its generator from the clock (or a constant); reseed it from
// the caller's generator so runs are reproducible and still vary with it.
template <class Problem>
void Reseed(Problem& problem, std::mt19937_64& rng) {
  problem.rng_alg_.seed(static_cast<unsigned>(rng()));
  problem.rng_gen_ =
      std::make_shared<std::function<int()>>(std::bind(*problem.rng_dist_, problem.rng_alg_));
}

CentralRelativePoseSacProblem::algorithm_t Algorithm(GeneralPoseSolver s) {
  switch (s) {
    case GeneralPoseSolver::kNister:
      return CentralRelativePoseSacProblem::NISTER;
    case GeneralPoseSolver::kSevenPoint:
      return CentralRelativePoseSacProblem::SEVENPT;
    case GeneralPoseSolver::kEightPoint:
      return CentralRelativePoseSacProblem::EIGHTPT;
    case GeneralPoseSolver::kStewenius:
      break;
  }
  return CentralRelativePoseSacProblem::STEWENIUS;
}

int SampleSize(GeneralPoseSolver s) {
  switch (s) {
    case GeneralPoseSolver::kSevenPoint:
      return 7;
    case GeneralPoseSolver::kEightPoint:
      return 8;
    default:
      return 5;
  }
}

// OpenGV's RANSAC on `problem` with the options' angular threshold (as
// OpenGV's 1 - cos), iteration cap and confidence, seeded from `rng`; the
// iterations go to `fit`. The model, or nullopt if none was found or it is
// not finite.
template <class Problem>
std::optional<typename Problem::model_t> RunRansac(std::shared_ptr<Problem> problem, const RelativePoseOptions& o,
                                                   std::mt19937_64& rng, ModelFit& fit) {
  Reseed(*problem, rng);
  opengv::sac::Ransac<Problem> ransac;
  ransac.sac_model_ = std::move(problem);
  ransac.threshold_ = 1.0 - std::cos(o.inlier_threshold_rad);
  ransac.max_iterations_ = o.max_iterations;
  ransac.probability_ = o.confidence;
  const bool found = ransac.computeModel();
  fit.iterations = ransac.iterations_;
  if (!found || !ransac.model_coefficients_.allFinite()) return std::nullopt;
  return ransac.model_coefficients_;
}

}  // namespace

ModelFit FitGeneralPose(const Correspondences& c, const RelativePoseOptions& o, std::mt19937_64& rng) {
  ModelFit fit;
  if (c.size() < static_cast<size_t>(SampleSize(o.general_solver))) return fit;
  Adapter data(c);
  const auto model = RunRansac(std::make_shared<CentralRelativePoseSacProblem>(
                                   data.adapter, Algorithm(o.general_solver), /*randomSeed=*/false),
                               o, rng, fit);
  if (!model) return fit;
  Eigen::Matrix3d rotation = model->block<3, 3>(0, 0);
  Eigen::Vector3d translation = model->col(3);
  if (!(translation.norm() > 1e-12)) return fit;
  translation.normalize();
  translation = CheiralTranslation(c, rotation, translation, o.inlier_threshold_rad);
  GeneralPose pose{rotation, translation};
  std::vector<uint32_t> inliers = PoseInliers(c, rotation, translation, o.inlier_threshold_rad);
  // Local optimisation as in the planar fitter, the cheirality vote after
  // each refinement. (Not opengv::relative_pose::optimize_nonlinear: its
  // Cayley rotation parameters are singular at 180 deg, and near it - a robot
  // turned round - it made the fit worse in the tests.)
  RefineUntilSettled(
      o.refine ? kPoseRefineRounds : 0, pose, inliers,
      [&](const GeneralPose& p, const std::vector<uint32_t>& inl) {
        GeneralPose refined = RefinePose(c, inl, p);
        refined.translation =
            CheiralTranslation(c, refined.rotation, refined.translation, o.inlier_threshold_rad);
        return std::optional(refined);
      },
      [&](const GeneralPose& p) {
        return PoseInliers(c, p.rotation, p.translation, o.inlier_threshold_rad);
      });
  fit.found = true;
  fit.rotation = pose.rotation;
  fit.translation = pose.translation;
  fit.inliers = std::move(inliers);
  return fit;
}

ModelFit FitGeneralRotation(const Correspondences& c, const RelativePoseOptions& o,
                            std::mt19937_64& rng) {
  ModelFit fit;
  if (c.size() < 2) return fit;
  Adapter data(c);
  const auto model =
      RunRansac(std::make_shared<RotationOnlySacProblem>(data.adapter, /*randomSeed=*/false), o, rng, fit);
  if (!model) return fit;
  Eigen::Matrix3d rotation = *model;
  std::vector<uint32_t> inliers = RotationInliers(c, rotation, o.inlier_threshold_rad);
  RefineUntilSettled(
      o.refine ? kRotationRefineRounds : 0, rotation, inliers,
      [&](const Eigen::Matrix3d&,
          const std::vector<uint32_t>& inl) -> std::optional<Eigen::Matrix3d> {
        if (inl.size() < 2) return std::nullopt;
        const std::vector<int> indices(inl.begin(), inl.end());
        const opengv::rotation_t refined =
            opengv::relative_pose::rotationOnly(data.adapter, indices);
        if (!refined.allFinite()) return std::nullopt;
        return refined;
      },
      [&](const Eigen::Matrix3d& r) { return RotationInliers(c, r, o.inlier_threshold_rad); });
  fit.found = true;
  fit.rotation = rotation;
  fit.inliers = std::move(inliers);
  return fit;
}

}  // namespace evermap::vision::internal
