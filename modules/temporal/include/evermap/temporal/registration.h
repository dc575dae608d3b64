// Planar point-to-point ICP (Besl & McKay 1992) for registering a cloud to a
// place's reference cloud: the robot moves on the floor, so the estimated
// transform is (x, y, yaw) while correspondences are found in 3D.
//
// Each iteration: transform the source by the current pose, pair every
// source point with its nearest target point (k-d tree) within the current
// correspondence distance, and solve the planar Procrustes problem in
// closed form (centroids, yaw = atan2 of the cross-covariance). The
// distance starts at max_correspondence_m and shrinks by 20 % per iteration
// to min_correspondence_m, so a coarse start still converges.
#pragma once

#include <memory>
#include <string>

#include "evermap/temporal/frame.h"
#include "evermap/temporal/temporal_options.h"

namespace evermap::temporal {

// One point per occupied voxel (the first point that fell into it), in the
// order the voxels were first hit.
Cloud VoxelDownsample(const Cloud& cloud, double voxel_m);
// About `n` points taken at an even stride (all if the cloud is smaller).
Cloud Subsample(const Cloud& cloud, size_t n);

// Nearest-neighbour index over a target cloud (k-d tree).
class PointIndex {
 public:
  explicit PointIndex(Cloud points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  const Cloud& points() const;
  // Index of the nearest point and its squared distance; false if empty.
  bool Nearest(const Eigen::Vector3f& q, size_t& index, float& dist2) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct IcpResult {
  Pose2D pose;              // source → target
  bool converged = false;   // accepted (see reason otherwise)
  int iterations = 0;
  double rms_m = 0.0;       // of the inliers at the final distance
  double inlier_fraction = 0.0;
  std::string reason;       // why it was not accepted
};

// Aligns `source` (points in the robot frame) to `target` starting from
// `initial`. Not converged (pose = initial) when too few inliers remain or
// the correction exceeds the limits of `options`.
IcpResult AlignPlanar(const PointIndex& target, const Cloud& source, const Pose2D& initial,
                      const RegistrationOptions& options);

}  // namespace evermap::temporal
