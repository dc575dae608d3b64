#include "render/light_map.h"

#include <algorithm>
#include <cmath>

namespace evermap::sim::render {
namespace {

constexpr float kSkyAmbient = 0.2f;
constexpr float kLampGain = 0.45f;
constexpr float kLampRadius = 2.5f;
constexpr float kSunGain = 0.5f;
constexpr float kLightStep_m = 0.5f;
constexpr std::int32_t kMaxSamplesPerAxis = 256;

std::int32_t SamplesAlong(float extent) {
  const auto n = static_cast<std::int32_t>(std::ceil(extent / kLightStep_m)) + 1;
  return std::clamp(n, 2, kMaxSamplesPerAxis);
}

}  // namespace

float LightAt(const Lighting& lighting, const Eigen::Vector3f& n, const Eigen::Vector3f& p) {
  float light = lighting.ambient + kSkyAmbient * lighting.daylight;
  if (lighting.lamps > 0.0f) {
    float sum = 0.0f;
    for (const Eigen::Vector3d& lamp : lighting.lamp_positions) {
      const Eigen::Vector3f d = lamp.cast<float>() - p;
      const float d2 = d.squaredNorm() + 1e-6f;
      sum += std::fabs(n.dot(d)) / std::sqrt(d2) / (1.0f + d2 / (kLampRadius * kLampRadius));
    }
    light += lighting.lamps * kLampGain * sum;
  }
  if (lighting.daylight > 0.0f && lighting.sun_direction.norm() > 0.0) {
    const Eigen::Vector3f s = lighting.sun_direction.normalized().cast<float>();
    light += lighting.daylight * kSunGain * std::max(0.0f, n.dot(s));
  }
  return light;
}

LightMap::LightMap(const std::vector<BoxFrame>& frames, const Lighting& lighting) {
  grids_.reserve(6 * frames.size());
  for (const BoxFrame& b : frames) {
    for (int face = 0; face < 6; ++face) {
      // Face extent as Coords() reports it (width, height).
      const Eigen::Vector3f size = 2.0f * b.half;
      const float width = face <= kFaceNegX ? size.y() : size.x();
      const float height = face >= kFaceTop ? size.y() : size.z();
      FaceGrid g;
      g.offset = static_cast<std::uint32_t>(samples_.size());
      g.nu = SamplesAlong(width);
      g.nv = SamplesAlong(height);
      const float step_u = width / static_cast<float>(g.nu - 1), step_v = height / static_cast<float>(g.nv - 1);
      g.inv_step_u = 1.0f / step_u;
      g.inv_step_v = 1.0f / step_v;
      const Eigen::Vector3f n = b.Normal(face);
      for (std::int32_t j = 0; j < g.nv; ++j) {
        for (std::int32_t i = 0; i < g.nu; ++i) {
          const Eigen::Vector3f p =
              FacePoint(b, face, step_u * static_cast<float>(i), step_v * static_cast<float>(j));
          samples_.push_back(LightAt(lighting, n, p));
        }
      }
      grids_.push_back(g);
    }
  }
}

}  // namespace evermap::sim::render
