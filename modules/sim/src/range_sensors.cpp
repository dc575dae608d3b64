#include "evermap/sim/range_sensors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Hits below this height are on the floor.
constexpr double kFloorEchoHeight_m = 0.01;

Eigen::Vector3d ToWorld(const Pose2& pose, const Eigen::Vector3d& body) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return {pose.x() + c * body.x() - s * body.y(), pose.y() + s * body.x() + c * body.y(), body.z()};
}

// A finite yaw and a position in the renderer's region (renderer.h).
void CheckRobotPose(const Renderer& renderer, const Pose2& pose, const std::string& what) {
  if (!std::isfinite(pose.z())) throw DataError(what + ": yaw " + config::FormatNumber(pose.z()) + " is not finite");
  renderer.CheckPosition({pose.x(), pose.y(), 0.0}, what);
}

}  // namespace

std::vector<SonarMount> SonarRing(const SonarOptions& options) {
  static constexpr std::array<double, 16> kYawDeg = {90,  50,   30,   10,   -10, -30, -50, -90,
                                                     -90, -130, -150, -170, 170, 150, 130, 90};
  std::vector<SonarMount> ring;
  ring.reserve(kYawDeg.size());
  for (size_t i = 0; i < kYawDeg.size(); ++i) {
    const double yaw = kYawDeg[i] * kDeg;
    // Front and rear half rings: the side sonars (+-90 deg) of each half sit
    // a little forward / backward so the two at each side are distinct.
    const double shift = i < 8 ? 0.05 : -0.05;
    const Eigen::Vector3d position(options.ring_radius_m * std::cos(yaw) + shift,
                                   options.ring_radius_m * std::sin(yaw), options.mount_height_m);
    ring.push_back({position, yaw});
  }
  return ring;
}

std::vector<double> SenseSonar(const Renderer& renderer, const Pose2& pose, const SonarOptions& options,
                               std::mt19937_64& rng) {
  CheckRobotPose(renderer, pose, "sonar: robot pose");
  const std::vector<SonarMount> ring = SonarRing(options);
  const int n = options.cone_rays;
  std::vector<Ray> rays;
  rays.reserve(ring.size() * n * n);
  for (const SonarMount& mount : ring) {
    const Eigen::Vector3d origin = ToWorld(pose, mount.position);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        // Offsets across the cone, inclusive of its edges when n > 1.
        const double a = n == 1 ? 0.0 : (static_cast<double>(i) / (n - 1) - 0.5) * options.cone_rad;
        const double e = n == 1 ? 0.0 : (static_cast<double>(j) / (n - 1) - 0.5) * options.cone_rad;
        const double yaw = pose.z() + mount.yaw + a;
        rays.push_back({origin, {std::cos(e) * std::cos(yaw), std::cos(e) * std::sin(yaw), std::sin(e)}});
      }
    }
  }
  const std::vector<RayHit> hits = renderer.Cast(rays, options.max_range_m);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> ranges(ring.size(), options.max_range_m);
  for (size_t k = 0; k < ring.size(); ++k) {
    double shortest = std::numeric_limits<double>::infinity();
    for (int r = 0; r < n * n; ++r) {
      // Ultrasound reflects specularly: the floor, met at grazing incidence
      // by the lower part of the cone, sends no echo back.
      const Ray& ray = rays[k * n * n + r];
      const double range = hits[k * n * n + r].range;
      if (std::isfinite(range) && ray.origin.z() + range * ray.direction.normalized().z() < kFloorEchoHeight_m) {
        continue;
      }
      shortest = std::min(shortest, range);
    }
    if (std::isfinite(shortest)) {
      const double sigma = options.noise_std_m + options.noise_std_fraction * shortest;
      ranges[k] = std::clamp(shortest + sigma * normal(rng), 0.0, options.max_range_m);
    }
  }
  return ranges;
}

std::vector<double> SenseLaser(const Renderer& renderer, const Pose2& pose, const LaserOptions& options,
                               std::mt19937_64& rng) {
  CheckRobotPose(renderer, pose, "laser: robot pose");
  const Eigen::Vector3d origin = ToWorld(pose, {options.mount_x_m, 0.0, options.mount_height_m});
  std::vector<Ray> rays(options.rays);
  for (int i = 0; i < options.rays; ++i) {
    const double yaw = pose.z() - 0.5 * options.fov_rad + options.fov_rad * i / (options.rays - 1);
    rays[i] = {origin, {std::cos(yaw), std::sin(yaw), 0.0}};
  }
  const std::vector<RayHit> hits = renderer.Cast(rays, options.max_range_m);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> ranges(options.rays);
  for (int i = 0; i < options.rays; ++i) {
    ranges[i] = std::isfinite(hits[i].range) ? std::max(0.0, hits[i].range + options.noise_std_m * normal(rng))
                                             : std::numeric_limits<double>::infinity();
  }
  return ranges;
}

}  // namespace evermap::sim
