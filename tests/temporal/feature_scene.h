// Synthetic feature scenes for the spectral feature place tests: features as
// bearings + 32-byte binary descriptors (no rendering), each present
// always, during office hours (9:00-17:00 on weekdays, synthetic_place.h's
// ObjectPresent) or outside them. An observation sees the present features
// with the robot's yaw, a little bearing noise and a few flipped descriptor
// bits, plus a few transient clutter features. Every generator is seeded by
// the caller.
#pragma once

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "evermap/vision/feature_set.h"
#include "evermap/vision/pinhole_camera.h"
#include "synthetic_place.h"

namespace evermap::temporal::testing {

enum class Presence { kAlways, kOfficeHours, kOutsideOfficeHours };

struct SceneFeature {
  Eigen::Vector3d bearing;  // place frame
  std::array<uint8_t, 32> descriptor{};
  Presence presence = Presence::kAlways;
};

inline bool PresentAt(const SceneFeature& f, Ticks t) {
  switch (f.presence) {
    case Presence::kAlways:
      return true;
    case Presence::kOfficeHours:
      return ObjectPresent(t);
    case Presence::kOutsideOfficeHours:
      return !ObjectPresent(t);
  }
  return false;
}

inline vision::PinholeIntrinsics TestCamera() {
  return vision::PinholeIntrinsics::FromHfov(320, 240, 58.0 * M_PI / 180.0);
}

// A random bearing inside the test camera's field of view.
inline Eigen::Vector3d RandomBearing(std::mt19937_64& rng) {
  const vision::PinholeIntrinsics k = TestCamera();
  std::uniform_real_distribution<double> u(0, k.width - 1), v(0, k.height - 1);
  return k.PixelToBearing({u(rng), v(rng)});
}

inline std::array<uint8_t, 32> RandomDescriptor(std::mt19937_64& rng) {
  std::array<uint8_t, 32> d{};
  std::uniform_int_distribution<int> byte(0, 255);
  for (uint8_t& b : d) b = static_cast<uint8_t>(byte(rng));
  return d;
}

inline std::vector<SceneFeature> RandomFeatures(int n, Presence presence, std::mt19937_64& rng) {
  std::vector<SceneFeature> out;
  for (int i = 0; i < n; ++i) out.push_back({RandomBearing(rng), RandomDescriptor(rng), presence});
  return out;
}

struct ObservationNoise {
  double max_yaw_deg = 2.0;      // the robot's heading at the place varies by this
  double bearing_sigma_deg = 0.02;
  int flipped_bits = 4;          // per descriptor
  int clutter = 2;               // transient features never seen again
};

// What the robot sees at time t.
inline vision::FeatureSet Observe(const std::vector<SceneFeature>& scene, Ticks t, std::mt19937_64& rng,
                                  const ObservationNoise& noise = {}) {
  std::uniform_real_distribution<double> yaw_deg(-noise.max_yaw_deg, noise.max_yaw_deg);
  std::normal_distribution<double> jitter(0.0, noise.bearing_sigma_deg * M_PI / 180.0);
  std::uniform_int_distribution<int> bit(0, 255);
  // A scene point at bearing b (place frame) is seen at Rz(-yaw) b.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-yaw_deg(rng) * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const vision::PinholeIntrinsics k = TestCamera();
  vision::FeatureSet set;
  set.descriptors = vision::DescriptorMatrix(vision::DescriptorKind::kBinary, 32);
  auto add = [&](const Eigen::Vector3d& b, std::array<uint8_t, 32> d) {
    const Eigen::Vector3d seen = (r * b + Eigen::Vector3d(0, jitter(rng), jitter(rng))).normalized();
    for (int i = 0; i < noise.flipped_bits; ++i) {
      const int j = bit(rng);
      d[static_cast<size_t>(j / 8)] ^= static_cast<uint8_t>(1u << (j % 8));
    }
    set.bearings.push_back(seen);
    set.pixels.push_back(k.BearingToPixel(seen).value_or(vision::Pixel{}));
    set.descriptors.AppendBinary(d);
  };
  for (const SceneFeature& f : scene) {
    if (PresentAt(f, t)) add(f.bearing, f.descriptor);
  }
  for (int i = 0; i < noise.clutter; ++i) add(RandomBearing(rng), RandomDescriptor(rng));
  return set;
}

inline Ticks At(int day, double hour) {
  return Monday() + static_cast<Ticks>((day * 24.0 + hour) * 3600.0 * kTicksPerSecond);
}

}  // namespace evermap::temporal::testing
