// Shared geometry of the pose fitters: inlier rules, errors, cheirality.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "pose_models.h"

namespace evermap::vision::internal {

int RansacIterations(double inlier_ratio, int sample_size, double confidence, int max_iterations) {
  const double p_good = std::pow(std::clamp(inlier_ratio, 0.0, 1.0), sample_size);
  if (p_good >= 1.0 - 1e-12) return 1;
  if (p_good <= 1e-12) return max_iterations;
  const double n = std::log(1.0 - confidence) / std::log(1.0 - p_good);
  return static_cast<int>(std::min<double>(max_iterations, std::ceil(std::max(1.0, n))));
}

Eigen::Matrix3d Essential(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& t) {
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return tx * rotation;
}

double EpipolarSine(const Eigen::Matrix3d& e, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d eb = e * b;          // normal of b's epipolar plane in A
  const Eigen::Vector3d eta = e.transpose() * a;  // normal of a's epipolar plane in B
  const double num = std::abs(a.dot(eb));
  // A bearing at an epipole constrains nothing; it is consistent with any plane.
  const double na = eb.norm();
  const double nb = eta.norm();
  const double sa = na > 1e-12 ? num / na : 0.0;
  const double sb = nb > 1e-12 ? num / nb : 0.0;
  return std::max(sa, sb);
}

int PoseInlierSign(const Eigen::Matrix3d& essential, const Eigen::Matrix3d& rotation,
                   const Eigen::Vector3d& translation, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, double max_sine) {
  if (EpipolarSine(essential, a, b) > max_sine) return 0;
  // Depths (l1, l2) with l1 a = l2 R b + t in the least-squares sense: both
  // positive for t, both negative for -t. With little parallax the sign is
  // noise: such a point fits either sign.
  const Eigen::Vector3d g = rotation * b;
  const double cg = a.dot(g);
  const double det = 1.0 - cg * cg;  // sin^2(parallax)
  const double min_parallax_sine = std::min(1.0, 2.0 * max_sine);
  if (det <= min_parallax_sine * min_parallax_sine) return 2;
  const double at = a.dot(translation);
  const double gt = -g.dot(translation);
  const double l1 = (at + cg * gt) / det;
  const double l2 = (cg * at + gt) / det;
  if (l1 > 0 && l2 > 0) return 1;
  if (l1 < 0 && l2 < 0) return -1;
  return 0;  // in front of one centre and behind the other: no point
}

std::vector<uint32_t> PoseInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& translation, double threshold_rad) {
  const Eigen::Matrix3d e = Essential(rotation, translation);
  const double max_sine = std::sin(threshold_rad);
  std::vector<uint32_t> inliers;
  inliers.reserve(c.size());
  for (size_t k = 0; k < c.size(); ++k) {
    const int sign = PoseInlierSign(e, rotation, translation, c.a[k], c.b[k], max_sine);
    if (sign == 1 || sign == 2) inliers.push_back(static_cast<uint32_t>(k));
  }
  return inliers;
}

SignedCounts CountPoseInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& translation, double max_sine) {
  const Eigen::Matrix3d e = Essential(rotation, translation);
  SignedCounts n;
  for (size_t k = 0; k < c.size(); ++k) {
    const int sign = PoseInlierSign(e, rotation, translation, c.a[k], c.b[k], max_sine);
    n.plus += sign == 1 || sign == 2;
    n.minus += sign == -1 || sign == 2;
  }
  return n;
}

std::vector<uint32_t> RotationInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                      double threshold_rad) {
  const double min_cos = std::cos(threshold_rad);
  std::vector<uint32_t> inliers;
  inliers.reserve(c.size());
  for (size_t k = 0; k < c.size(); ++k) {
    if (c.a[k].dot(rotation * c.b[k]) >= min_cos) inliers.push_back(static_cast<uint32_t>(k));
  }
  return inliers;
}

double PoseRmsError(const Correspondences& c, const Eigen::Matrix3d& rotation,
                    const Eigen::Vector3d& translation, std::span<const uint32_t> indices) {
  if (indices.empty()) return 0.0;
  const Eigen::Matrix3d e = Essential(rotation, translation);
  double sum = 0.0;
  for (uint32_t k : indices) {
    const double angle = std::asin(std::min(1.0, EpipolarSine(e, c.a[k], c.b[k])));
    sum += angle * angle;
  }
  return std::sqrt(sum / static_cast<double>(indices.size()));
}

double RotationRmsError(const Correspondences& c, const Eigen::Matrix3d& rotation,
                        std::span<const uint32_t> indices) {
  if (indices.empty()) return 0.0;
  double sum = 0.0;
  for (uint32_t k : indices) {
    const Eigen::Vector3d rb = rotation * c.b[k];
    const double angle = std::atan2(c.a[k].cross(rb).norm(), c.a[k].dot(rb));
    sum += angle * angle;
  }
  return std::sqrt(sum / static_cast<double>(indices.size()));
}

Eigen::Vector3d CheiralTranslation(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                   const Eigen::Vector3d& translation, double threshold_rad) {
  const SignedCounts n = CountPoseInliers(c, rotation, translation, std::sin(threshold_rad));
  return n.minus > n.plus ? Eigen::Vector3d(-translation) : translation;
}

Eigen::Matrix3d RotZ(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace evermap::vision::internal
