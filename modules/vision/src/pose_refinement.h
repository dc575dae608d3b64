// Internal: the local optimisation shared by the pose fitters (relative_pose.h,
// step 2), for both pose parameterisations.
//
// RefinePose minimises, over the correspondences `indices`, the signed
// epipolar residuals of each (a, b) with E = [t]x R:
//     r_a = a.E b / |E b|,   r_b = a.E b / |E^T a|
// (the sines of the angles between a, b and their epipolar planes; their
// larger magnitude is EpipolarSine). Levenberg-Marquardt: at most 20
// iterations, damping lambda from 1e-4 (x10 on a rejected step, /10 down to
// 1e-9 on an accepted one, give up at 1e6), Jacobian by central differences
// (step 1e-6) through the parameterisation's Plus, stop when a step is below
// 1e-12 or gains less than 1e-15 of the cost. With fewer than Dof + 1
// correspondences the pose is returned unchanged (a minimal sample is fitted
// exactly; refining it would fit the noise).
//
// The parameterisations, with their Plus(x, delta):
//   PlanarPose  2 DOF: (yaw, alpha) on S1 x S1, both wrapped into [-pi, pi).
//   GeneralPose 5 DOF: R exp([w]x) (rotation vector w, no singularity at
//               180 deg, unlike Cayley parameters) and t + d1 e1 + d2 e2
//               renormalised, (e1, e2) a tangent basis of the sphere at t.
//
// Why a small LM here and not Ceres (a project dependency): the problems have
// 2 or 5 parameters and a few hundred residuals, solved a few times per
// RANSAC winner, where Ceres would add a problem set-up per solve and bring
// its own trust-region and stopping rules, changing every fitted pose. This
// loop gives the planar fitter's former results bit for bit and the general
// fitter's to ~1e-10 (its cost used to be summed in another order).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "pose_models.h"

namespace evermap::vision::internal {

// R = Rz(yaw), t = (cos alpha, sin alpha, 0).
struct PlanarPose {
  double yaw_rad = 0.0;
  double alpha_rad = 0.0;
  Eigen::Matrix3d R() const { return RotZ(yaw_rad); }
  Eigen::Vector3d t() const { return {std::cos(alpha_rad), std::sin(alpha_rad), 0.0}; }
};

// R and the unit translation direction t.
struct GeneralPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::UnitX();
};

PlanarPose RefinePose(const Correspondences& c, std::span<const uint32_t> indices, PlanarPose pose);
GeneralPose RefinePose(const Correspondences& c, std::span<const uint32_t> indices,
                       GeneralPose pose);

// A refinement that keeps fewer than this fraction of the inliers is rejected.
inline constexpr double kMinKeptInliers = 0.9;

// Refine-and-reselect (the local optimisation of every fitter): at most
// `rounds` times, refined = refine(model, inliers) (nullopt: stop) and its
// inliers again = select(refined); stop if again loses more than 10 % of the
// inliers (model and inliers stay), else adopt both and stop once the set no
// longer changes (a sample-based hypothesis sits off-centre in its set).
template <class Model, class Refine, class Select>
void RefineUntilSettled(int rounds, Model& model, std::vector<uint32_t>& inliers, Refine refine,
                        Select select) {
  for (int round = 0; round < rounds; ++round) {
    std::optional<Model> refined = refine(std::as_const(model), std::as_const(inliers));
    if (!refined) return;
    std::vector<uint32_t> again = select(std::as_const(*refined));
    if (again.size() < kMinKeptInliers * inliers.size()) return;
    model = std::move(*refined);
    const bool same = again == inliers;
    inliers = std::move(again);
    if (same) return;
  }
}

}  // namespace evermap::vision::internal
