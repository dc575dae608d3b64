#include "evermap/sim/odometry_noise.h"

#include <cmath>
#include <numbers>

namespace evermap::sim {
namespace {
double Wrap(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}
}  // namespace

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return {a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(), Wrap(a.z() + b.z())};
}

Pose2 Between(const Pose2& from, const Pose2& to) {
  const double c = std::cos(from.z()), s = std::sin(from.z());
  const double dx = to.x() - from.x(), dy = to.y() - from.y();
  return {c * dx + s * dy, -s * dx + c * dy, Wrap(to.z() - from.z())};
}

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
  return {inc.x() + e.x(), inc.y() + e.y(), Wrap(inc.z() + e.z())};
}

}  // namespace evermap::sim
