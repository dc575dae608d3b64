#include "evermap/sim/odometry_noise.h"

#include <cmath>

#include "evermap/core/pose2d.h"

namespace evermap::sim {
namespace {
evermap::Pose2D ToPose(const Pose2& p) { return {p.x(), p.y(), p.z()}; }
Pose2 ToVector(const evermap::Pose2D& p) { return {p.x, p.y, p.yaw}; }
}  // namespace

Pose2 Compose(const Pose2& a, const Pose2& b) { return ToVector(evermap::Compose(ToPose(a), ToPose(b))); }

Pose2 Between(const Pose2& from, const Pose2& to) { return ToVector(evermap::Between(ToPose(from), ToPose(to))); }

OdometryNoise::OdometryNoise(const OdometryNoiseOptions& options, std::uint64_t seed)
    : options_(options), rng_(seed) {}

Pose2 OdometryNoise::SampleError(double distance_m, double turn_rad) {
  const double d = std::abs(distance_m), r = std::abs(turn_rad);
  const double sigma_t = std::sqrt(options_.trans_std_per_sqrt_m * options_.trans_std_per_sqrt_m * d +
                                   options_.trans_std_per_sqrt_rad * options_.trans_std_per_sqrt_rad * r);
  const double sigma_r = std::sqrt(options_.rot_std_per_sqrt_m * options_.rot_std_per_sqrt_m * d +
                                   options_.rot_std_per_sqrt_rad * options_.rot_std_per_sqrt_rad * r);
  const double ex = sigma_t * normal_(rng_);
  const double ey = sigma_t * normal_(rng_);
  const double er = sigma_r * normal_(rng_);
  return {ex, ey, er};
}

Pose2 OdometryNoise::Corrupt(const Pose2& inc) {
  const Pose2 e = SampleError(std::hypot(inc.x(), inc.y()), inc.z());
  return {inc.x() + e.x(), inc.y() + e.y(), WrapToPi(inc.z() + e.z())};
}

}  // namespace evermap::sim
