// General (5-DOF) pose and 3-DOF rotation fitters on OpenGV (relative_pose.h,
// step 2 "general" and step 3).
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <opengv/relative_pose/CentralRelativeAdapter.hpp>
#include <opengv/relative_pose/methods.hpp>
#include <opengv/sac/Ransac.hpp>
#include <opengv/sac_problems/relative_pose/CentralRelativePoseSacProblem.hpp>
#include <opengv/sac_problems/relative_pose/RotationOnlySacProblem.hpp>

#include "pose_models.h"

namespace evermap::vision::internal {
namespace {

using opengv::sac_problems::relative_pose::CentralRelativePoseSacProblem;
using opengv::sac_problems::relative_pose::RotationOnlySacProblem;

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

// Levenberg-Marquardt on R exp([w]x) and t on the unit sphere (5 DOF) over
// the signed epipolar residuals of the inliers; central-difference Jacobian.
void RefineGeneralPose(const Correspondences& c, std::span<const uint32_t> idx,
                       Eigen::Matrix3d& rotation, Eigen::Vector3d& translation) {
  const Eigen::Index m = static_cast<Eigen::Index>(2 * idx.size());
  auto residuals = [&](const Eigen::Matrix3d& r, const Eigen::Vector3d& t, Eigen::VectorXd& out) {
    const Eigen::Matrix3d e = Essential(r, t);
    for (size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3d& a = c.a[idx[k]];
      const Eigen::Vector3d& b = c.b[idx[k]];
      const Eigen::Vector3d eb = e * b;
      const Eigen::Vector3d eta = e.transpose() * a;
      const double num = a.dot(eb);
      out(static_cast<Eigen::Index>(2 * k)) = num / std::max(eb.norm(), 1e-12);
      out(static_cast<Eigen::Index>(2 * k + 1)) = num / std::max(eta.norm(), 1e-12);
    }
    return out.squaredNorm();
  };
  auto apply = [&](const Eigen::Matrix<double, 5, 1>& d, Eigen::Matrix3d& r, Eigen::Vector3d& t) {
    // Tangent basis of the sphere at the current t.
    const Eigen::Vector3d e1 = translation.unitOrthogonal();
    const Eigen::Vector3d e2 = translation.cross(e1);
    const Eigen::Vector3d w = d.head<3>();
    r = rotation * (w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                 : Eigen::Matrix3d::Identity());
    t = (translation + d(3) * e1 + d(4) * e2).normalized();
  };
  Eigen::VectorXd r0(m), rp(m), rm(m);
  Eigen::Matrix<double, Eigen::Dynamic, 5> jac(m, 5);
  double cost = residuals(rotation, translation, r0);
  double lambda = 1e-4;
  constexpr double kStep = 1e-6;
  Eigen::Matrix3d rt;
  Eigen::Vector3d tt;
  for (int iteration = 0; iteration < 20; ++iteration) {
    for (int p = 0; p < 5; ++p) {
      Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
      d(p) = kStep;
      apply(d, rt, tt);
      residuals(rt, tt, rp);
      d(p) = -kStep;
      apply(d, rt, tt);
      residuals(rt, tt, rm);
      jac.col(p) = (rp - rm) / (2 * kStep);
    }
    const Eigen::Matrix<double, 5, 5> jtj = jac.transpose() * jac;
    const Eigen::Matrix<double, 5, 1> jtr = jac.transpose() * r0;
    bool accepted = false;
    while (lambda < 1e6) {
      Eigen::Matrix<double, 5, 5> h = jtj;
      h.diagonal() *= 1.0 + lambda;
      const Eigen::Matrix<double, 5, 1> step = h.ldlt().solve(-jtr);
      if (!step.allFinite()) break;
      apply(step, rt, tt);
      const double next = residuals(rt, tt, rp);
      if (next < cost) {
        const bool converged = step.norm() < 1e-12 || cost - next < 1e-15 * cost;
        rotation = rt;
        translation = tt;
        r0 = rp;
        cost = next;
        lambda = std::max(1e-9, lambda / 10);
        accepted = true;
        if (converged) return;
        break;
      }
      lambda *= 10;
    }
    if (!accepted) return;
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
  std::vector<uint32_t> inliers = PoseInliers(c, rotation, translation, o.inlier_threshold_rad);
  // Local optimisation as in the planar fitter: refine, re-select, repeat.
  // (Not opengv::relative_pose::optimize_nonlinear: its Cayley rotation
  // parameters are singular at 180 deg, and near it - a robot turned round -
  // it made the fit worse in the tests.)
  for (int round = 0; o.refine && round < 5 && inliers.size() >= 6; ++round) {
    Eigen::Matrix3d r = rotation;
    Eigen::Vector3d t = translation;
    RefineGeneralPose(c, inliers, r, t);
    t = CheiralTranslation(c, r, t, o.inlier_threshold_rad);
    std::vector<uint32_t> again = PoseInliers(c, r, t, o.inlier_threshold_rad);
    if (again.size() < 0.9 * inliers.size()) break;
    rotation = r;
    translation = t;
    const bool same = again == inliers;
    inliers = std::move(again);
    if (same) break;
  }
  fit.found = true;
  fit.rotation = rotation;
  fit.translation = translation;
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
  for (int round = 0; o.refine && round < 10 && inliers.size() >= 2; ++round) {
    const std::vector<int> indices(inliers.begin(), inliers.end());
    const opengv::rotation_t refined = opengv::relative_pose::rotationOnly(data.adapter, indices);
    if (!refined.allFinite()) break;
    std::vector<uint32_t> again = RotationInliers(c, refined, o.inlier_threshold_rad);
    if (again.size() < 0.9 * inliers.size()) break;
    rotation = refined;
    const bool same = again == inliers;
    inliers = std::move(again);
    if (same) break;
  }
  fit.found = true;
  fit.rotation = rotation;
  fit.inliers = std::move(inliers);
  return fit;
}

}  // namespace evermap::vision::internal
