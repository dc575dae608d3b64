// Planar-motion pose and yaw-only rotation fitters (relative_pose.h, step 2
// "planar" and step 3): the minimal solvers, the hypothesise-and-verify
// loops; the local optimisation is pose_refinement.h's.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/SVD>

#include "evermap/vision/angles.h"
#include "pose_models.h"
#include "pose_refinement.h"

namespace evermap::vision::internal {
namespace {

constexpr int kRefineRounds = 10;  // refine-and-reselect rounds at most

// Rows of the linear epipolar constraint in x = (sin a, cos a, sin b', cos b').
Eigen::Matrix<double, 1, 4> ConstraintRow(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {a.x() * b.z(), -a.y() * b.z(), a.z() * b.x(), a.z() * b.y()};
}

// The 2-point minimal solver; returns the number of poses written (0-2).
int SolvePlanarTwoPoint(const Correspondences& c, size_t i, size_t j,
                        std::array<PlanarPose, 2>& out) {
  Eigen::Matrix<double, 2, 4> m;
  m.row(0) = ConstraintRow(c.a[i], c.b[i]);
  m.row(1) = ConstraintRow(c.a[j], c.b[j]);
  const Eigen::JacobiSVD<Eigen::Matrix<double, 2, 4>> svd(m, Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  // Bearings (near) the horizon give (near) zero rows: no constraint on the pose.
  if (!(s(1) > 1e-9) || s(1) < 1e-6 * s(0)) return 0;
  const Eigen::Vector4d u = svd.matrixV().col(2);
  const Eigen::Vector4d v = svd.matrixV().col(3);
  // |x[0:2]|^2 - |x[2:4]|^2 = 0 for x = l u + m v.
  const double qa = u.head<2>().squaredNorm() - u.tail<2>().squaredNorm();
  const double qb = 2.0 * (u.head<2>().dot(v.head<2>()) - u.tail<2>().dot(v.tail<2>()));
  const double qc = v.head<2>().squaredNorm() - v.tail<2>().squaredNorm();
  std::array<std::array<double, 2>, 2> lm{};
  int roots = 0;
  const bool l_free = std::abs(qa) >= std::abs(qc);  // solve for l with m = 1, or the reverse
  const double p2 = l_free ? qa : qc;
  if (std::abs(p2) < 1e-15) return 0;
  const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);  // < 0 only through noise
  const double sq = std::sqrt(disc);
  for (double sign : {1.0, -1.0}) {
    const double r = (-qb + sign * sq) / (2.0 * p2);
    lm[roots++] = l_free ? std::array<double, 2>{r, 1.0} : std::array<double, 2>{1.0, r};
    if (sq == 0.0) break;
  }
  int n = 0;
  for (int k = 0; k < roots; ++k) {
    const Eigen::Vector4d x = lm[k][0] * u + lm[k][1] * v;
    if (x.head<2>().norm() < 1e-12 || x.tail<2>().norm() < 1e-12) continue;
    const double alpha = std::atan2(x(0), x(1));
    const double beta = std::atan2(x(2), x(3));
    out[n++] = {WrapToPi(alpha + beta), alpha};
  }
  return n;
}

// Two distinct indices, both bearings of the pair separated by more than
// `min_angle_rad` (coincident bearings add no constraint).
bool DrawPair(const Correspondences& c, std::mt19937_64& rng, double min_cos, size_t& i,
              size_t& j) {
  std::uniform_int_distribution<size_t> pick(0, c.size() - 1);
  for (int attempt = 0; attempt < 10; ++attempt) {
    i = pick(rng);
    j = pick(rng);
    if (i != j && c.a[i].dot(c.a[j]) < min_cos && c.b[i].dot(c.b[j]) < min_cos) return true;
  }
  return false;
}

}  // namespace

ModelFit FitPlanarPose(const Correspondences& c, const RelativePoseOptions& o, std::mt19937_64& rng) {
  ModelFit fit;
  if (c.size() < 2) return fit;
  const double max_sine = std::sin(o.inlier_threshold_rad);
  const double min_cos = std::cos(o.inlier_threshold_rad);
  PlanarPose best;
  size_t best_count = 0;
  int needed = o.max_iterations;
  std::array<PlanarPose, 2> hyps;
  for (int it = 0; it < needed && it < o.max_iterations; ++it) {
    ++fit.iterations;
    size_t i = 0, j = 0;
    if (!DrawPair(c, rng, min_cos, i, j)) continue;
    const int n = SolvePlanarTwoPoint(c, i, j, hyps);
    for (int h = 0; h < n; ++h) {
      PlanarPose hyp = hyps[h];
      const SignedCounts counts = CountPoseInliers(c, hyp.R(), hyp.t(), max_sine);
      if (counts.minus > counts.plus) hyp.alpha_rad = WrapToPi(hyp.alpha_rad + std::numbers::pi);
      const size_t count = counts.best();
      if (!fit.found || count > best_count) {
        fit.found = true;
        best = hyp;
        best_count = count;
        needed = RansacIterations(double(count) / double(c.size()), 2, o.confidence,
                                  o.max_iterations);
      }
    }
  }
  if (!fit.found) return fit;
  std::vector<uint32_t> inliers = PoseInliers(c, best.R(), best.t(), o.inlier_threshold_rad);
  // Local optimisation: refine on the inliers, re-select, until the set settles.
  RefineUntilSettled(
      o.refine ? kRefineRounds : 0, best, inliers,
      [&](const PlanarPose& p, const std::vector<uint32_t>& inl) {
        return std::optional(RefinePose(c, inl, p));
      },
      [&](const PlanarPose& p) { return PoseInliers(c, p.R(), p.t(), o.inlier_threshold_rad); });
  fit.rotation = best.R();
  fit.translation = best.t();
  fit.inliers = std::move(inliers);
  return fit;
}

ModelFit FitPlanarRotation(const Correspondences& c, const RelativePoseOptions& o,
                           std::mt19937_64& rng) {
  ModelFit fit;
  if (c.size() == 0) return fit;
  // a . Rz(yaw) b = cos(yaw) dot_xy + sin(yaw) cross_z + z_z.
  const size_t n = c.size();
  std::vector<double> dot_xy(n), cross_z(n), z_z(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d& a = c.a[k];
    const Eigen::Vector3d& b = c.b[k];
    dot_xy[k] = a.x() * b.x() + a.y() * b.y();
    cross_z[k] = a.y() * b.x() - a.x() * b.y();
    z_z[k] = a.z() * b.z();
  }
  const double min_cos = std::cos(o.inlier_threshold_rad);
  auto count = [&](double yaw) {
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    size_t inl = 0;
    for (size_t k = 0; k < n; ++k) inl += cy * dot_xy[k] + sy * cross_z[k] + z_z[k] >= min_cos;
    return inl;
  };
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  double best = 0.0;
  size_t best_count = 0;
  int needed = o.max_iterations;
  for (int it = 0; it < needed && it < o.max_iterations; ++it) {
    const size_t k = pick(rng);
    const Eigen::Vector3d& a = c.a[k];
    const Eigen::Vector3d& b = c.b[k];
    // Near the poles the azimuth is undefined.
    if (a.head<2>().norm() < 0.1 || b.head<2>().norm() < 0.1) continue;
    const double yaw = WrapToPi(std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x()));
    const size_t inl = count(yaw);
    if (!fit.found || inl > best_count) {
      fit.found = true;
      best = yaw;
      best_count = inl;
      needed = RansacIterations(double(inl) / double(n), 1, o.confidence, o.max_iterations);
    }
  }
  if (!fit.found) return fit;
  std::vector<uint32_t> inliers = RotationInliers(c, RotZ(best), o.inlier_threshold_rad);
  // Refined in closed form: the yaw maximising sum a . Rz(yaw) b.
  RefineUntilSettled(
      o.refine ? kRefineRounds : 0, best, inliers,
      [&](double, const std::vector<uint32_t>& inl) -> std::optional<double> {
        if (inl.empty()) return std::nullopt;
        double s = 0.0, cs = 0.0;
        for (uint32_t k : inl) {
          s += cross_z[k];
          cs += dot_xy[k];
        }
        return std::atan2(s, cs);
      },
      [&](double yaw) { return RotationInliers(c, RotZ(yaw), o.inlier_threshold_rad); });
  fit.rotation = RotZ(best);
  fit.inliers = std::move(inliers);
  return fit;
}

}  // namespace evermap::vision::internal
