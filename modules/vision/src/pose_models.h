// Internal: the model fitters behind EstimateRelativePose (relative_pose.h
// documents the conventions and the method). Each returns the best model it
// found with its inliers under the shared inlier rules below.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "evermap/vision/relative_pose.h"

namespace evermap::vision::internal {

// a[k] in the reference frame A, b[k] in the query frame B.
struct Correspondences {
  std::span<const Eigen::Vector3d> a;
  std::span<const Eigen::Vector3d> b;
  size_t size() const { return a.size(); }
};

struct ModelFit {
  bool found = false;  // some non-degenerate sample produced a model
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // unit; zero for rotation models
  std::vector<uint32_t> inliers;
  int iterations = 0;
};

// Hypotheses needed to draw one all-inlier sample of `sample_size` with
// probability `confidence` at the given inlier ratio, capped by max_iterations.
int RansacIterations(double inlier_ratio, int sample_size, double confidence, int max_iterations);

// Symmetric epipolar error of one correspondence: the sine of the larger of
// the angles between a (b) and its epipolar plane in A (B).
double EpipolarSine(const Eigen::Matrix3d& essential, const Eigen::Vector3d& a,
                    const Eigen::Vector3d& b);
Eigen::Matrix3d Essential(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// Inlier rule of a pose (relative_pose.h) including cheirality: 1 if (a, b)
// is an inlier of (R, t), -1 if of (R, -t), 2 if of both (too little
// parallax to tell), 0 if of neither.
int PoseInlierSign(const Eigen::Matrix3d& essential, const Eigen::Matrix3d& rotation,
                   const Eigen::Vector3d& translation, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, double max_sine);
struct SignedCounts {
  size_t plus = 0;   // inliers of (R, t)
  size_t minus = 0;  // inliers of (R, -t)
  size_t best() const { return plus > minus ? plus : minus; }
};
SignedCounts CountPoseInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& translation, double max_sine);
// Inliers of (R, t) (not of -t).
std::vector<uint32_t> PoseInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& translation, double threshold_rad);
std::vector<uint32_t> RotationInliers(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                      double threshold_rad);
// RMS of the errors (radians) of the given correspondences under each rule.
double PoseRmsError(const Correspondences& c, const Eigen::Matrix3d& rotation,
                    const Eigen::Vector3d& translation, std::span<const uint32_t> indices);
double RotationRmsError(const Correspondences& c, const Eigen::Matrix3d& rotation,
                        std::span<const uint32_t> indices);

// +t or -t, whichever has more inliers (the cheirality vote).
Eigen::Vector3d CheiralTranslation(const Correspondences& c, const Eigen::Matrix3d& rotation,
                                   const Eigen::Vector3d& translation, double threshold_rad);

Eigen::Matrix3d RotZ(double yaw_rad);

// Planar (planar_pose.cpp) and general OpenGV (general_pose.cpp) fitters.
ModelFit FitPlanarPose(const Correspondences& c, const RelativePoseOptions& o, std::mt19937_64& rng);
ModelFit FitPlanarRotation(const Correspondences& c, const RelativePoseOptions& o,
                           std::mt19937_64& rng);
ModelFit FitGeneralPose(const Correspondences& c, const RelativePoseOptions& o, std::mt19937_64& rng);
ModelFit FitGeneralRotation(const Correspondences& c, const RelativePoseOptions& o,
                            std::mt19937_64& rng);

}  // namespace evermap::vision::internal
