// Levenberg-Marquardt over the signed epipolar residuals, one loop for both
// pose parameterisations (pose_refinement.h).
#include "pose_refinement.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "evermap/vision/angles.h"

namespace evermap::vision::internal {
namespace {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

// Each parameterisation: its DOF, Plus, and the (R, t) it stands for.
template <class Pose>
constexpr int kDof = 0;
template <>
constexpr int kDof<PlanarPose> = 2;
template <>
constexpr int kDof<GeneralPose> = 5;

PlanarPose Plus(const PlanarPose& p, const Vec<2>& d) {
  return {WrapToPi(p.yaw_rad + d(0)), WrapToPi(p.alpha_rad + d(1))};
}

GeneralPose Plus(const GeneralPose& p, const Vec<5>& d) {
  const Eigen::Vector3d e1 = p.translation.unitOrthogonal();
  const Eigen::Vector3d e2 = p.translation.cross(e1);
  const Eigen::Vector3d w = d.head<3>();
  GeneralPose next;
  next.rotation =
      p.rotation * (w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                 : Eigen::Matrix3d::Identity());
  next.translation = (p.translation + d(3) * e1 + d(4) * e2).normalized();
  return next;
}

Eigen::Matrix3d RotationOf(const PlanarPose& p) { return p.R(); }
Eigen::Vector3d TranslationOf(const PlanarPose& p) { return p.t(); }
const Eigen::Matrix3d& RotationOf(const GeneralPose& p) { return p.rotation; }
const Eigen::Vector3d& TranslationOf(const GeneralPose& p) { return p.translation; }

// The residuals (two per correspondence, pose_refinement.h) into `out`;
// returns their squared sum.
template <class Pose>
double Residuals(const Correspondences& c, std::span<const uint32_t> idx, const Pose& pose,
                 Eigen::VectorXd& out) {
  const Eigen::Matrix3d e = Essential(RotationOf(pose), TranslationOf(pose));
  double cost = 0.0;
  for (size_t k = 0; k < idx.size(); ++k) {
    const Eigen::Vector3d& a = c.a[idx[k]];
    const Eigen::Vector3d& b = c.b[idx[k]];
    const Eigen::Vector3d eb = e * b;
    const Eigen::Vector3d eta = e.transpose() * a;
    const double num = a.dot(eb);
    const double ra = num / std::max(eb.norm(), 1e-12);
    const double rb = num / std::max(eta.norm(), 1e-12);
    out(static_cast<Eigen::Index>(2 * k)) = ra;
    out(static_cast<Eigen::Index>(2 * k + 1)) = rb;
    cost += ra * ra + rb * rb;
  }
  return cost;
}

template <class Pose>
Pose LevenbergMarquardt(const Correspondences& c, std::span<const uint32_t> idx, Pose pose) {
  constexpr int N = kDof<Pose>;
  if (idx.size() < static_cast<size_t>(N + 1)) return pose;
  constexpr double kStep = 1e-6;  // central differences
  const Eigen::Index m = static_cast<Eigen::Index>(2 * idx.size());
  Eigen::VectorXd r(m), rp(m), rm(m);
  Eigen::Matrix<double, Eigen::Dynamic, N> jac(m, N);
  double cost = Residuals(c, idx, pose, r);
  double lambda = 1e-4;
  for (int iteration = 0; iteration < 20; ++iteration) {
    for (int p = 0; p < N; ++p) {
      Vec<N> d = Vec<N>::Zero();
      d(p) = kStep;
      Residuals(c, idx, Plus(pose, d), rp);
      d(p) = -kStep;
      Residuals(c, idx, Plus(pose, d), rm);
      jac.col(p) = (rp - rm) / (2 * kStep);
    }
    const Eigen::Matrix<double, N, N> jtj = jac.transpose() * jac;
    const Vec<N> jtr = jac.transpose() * r;
    bool accepted = false;
    while (lambda < 1e6) {
      Eigen::Matrix<double, N, N> h = jtj;
      h.diagonal() *= 1.0 + lambda;
      const Vec<N> step = h.ldlt().solve(-jtr);
      if (!step.allFinite()) break;
      const Pose next = Plus(pose, step);
      const double next_cost = Residuals(c, idx, next, rp);
      if (next_cost < cost) {
        const bool converged = step.norm() < 1e-12 || cost - next_cost < 1e-15 * cost;
        pose = next;
        r = rp;
        cost = next_cost;
        lambda = std::max(1e-9, lambda / 10);
        accepted = true;
        if (converged) return pose;
        break;
      }
      lambda *= 10;
    }
    if (!accepted) break;
  }
  return pose;
}

}  // namespace

PlanarPose RefinePose(const Correspondences& c, std::span<const uint32_t> indices,
                      PlanarPose pose) {
  return LevenbergMarquardt(c, indices, pose);
}

GeneralPose RefinePose(const Correspondences& c, std::span<const uint32_t> indices,
                       GeneralPose pose) {
  return LevenbergMarquardt(c, indices, std::move(pose));
}

}  // namespace evermap::vision::internal
