// Odometry error model: each motion increment (in the robot frame) gets
// Gaussian errors whose variance grows linearly with the distance driven
// and the angle turned in that increment (a random walk), so the statistics
// of the accumulated error do not depend on how finely the motion is cut:
//   forward and lateral error: sigma_t^2 = a_tm^2 |d| + a_tr^2 |dtheta|
//   heading error:             sigma_r^2 = a_rm^2 |d| + a_rr^2 |dtheta|
// (a_tm = trans_std_per_sqrt_m, a_tr = trans_std_per_sqrt_rad,
//  a_rm = rot_std_per_sqrt_m,  a_rr = rot_std_per_sqrt_rad).
#pragma once

#include <random>

#include <Eigen/Core>

#include "evermap/sim/rig_options.h"

namespace evermap::sim {

// (x, y, yaw) in metres and radians: the robot state as a vector (the
// simulator integrates and perturbs it with Eigen arithmetic).
using Pose2 = Eigen::Vector3d;

// evermap::Compose / Between (evermap/core/pose2d.h) on the vector form:
// a (+) b, b expressed in a's frame, composed onto a; yaw in [-pi, pi).
Pose2 Compose(const Pose2& a, const Pose2& b);
// The increment d with Compose(from, d) == to.
Pose2 Between(const Pose2& from, const Pose2& to);

class OdometryNoise {
 public:
  OdometryNoise(const OdometryNoiseOptions& options, std::uint64_t seed);
  // A noisy version of the true robot-frame increment.
  Pose2 Corrupt(const Pose2& true_increment);
  // The error of driving `distance_m` and turning `turn_rad` in one go, as an
  // increment to compose onto a true pose.
  Pose2 SampleError(double distance_m, double turn_rad);

 private:
  OdometryNoiseOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace evermap::sim
