// Lighting of the scene's surfaces, precomputed per box face on a grid and
// bilinearly interpolated at hits, so the per-pixel cost does not grow with
// the number of lamps.
//
// Lighting model (no shadow rays), at point p with face normal n:
//   light = ambient + kSkyAmbient daylight
//         + lamps * sum_i kLampGain |n . l_i| / (1 + (d_i / kLampRadius)^2)
//         + daylight * kSunGain * max(0, n . s)
// l_i: unit vector to lamp i at distance d_i; s: unit sun direction.
// Grid: samples every <= kLightStep_m along each face axis (at least the 4
// corners, at most kMaxSamplesPerAxis per axis).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "evermap/sim/scene.h"
#include "render/box_geometry.h"

namespace evermap::sim::render {

// The lighting model above at one point (the exact, unsampled value).
float LightAt(const Lighting& lighting, const Eigen::Vector3f& normal, const Eigen::Vector3f& p);

class LightMap {
 public:
  LightMap(const std::vector<BoxFrame>& frames, const Lighting& lighting);

  // Interpolated light on face `face` of box `box` at face coordinates c.
  float At(std::uint32_t box, const FaceCoords& c) const;

  // At() for n points (u[k], v[k]) on one face, with the same arithmetic.
  // The grid cell and weights are found in a loop of its own, which
  // vectorises; only the sample loads are per point.
  template <int kN>
  void AtN(std::uint32_t box, int face, const float* u, const float* v, float* out) const {
    const FaceGrid& g = grids_[6 * box + static_cast<std::uint32_t>(face)];
    const float x_max = static_cast<float>(g.nu - 1), y_max = static_cast<float>(g.nv - 1);
    float fx[kN], fy[kN];
    std::int32_t cell[kN];
    for (int k = 0; k < kN; ++k) {
      const float x = std::clamp(u[k] * g.inv_step_u, 0.0f, x_max);
      const float y = std::clamp(v[k] * g.inv_step_v, 0.0f, y_max);
      const std::int32_t i = std::min(static_cast<std::int32_t>(x), g.nu - 2);
      const std::int32_t j = std::min(static_cast<std::int32_t>(y), g.nv - 2);
      fx[k] = x - static_cast<float>(i);
      fy[k] = y - static_cast<float>(j);
      cell[k] = j * g.nu + i;
    }
    const float* samples = samples_.data() + g.offset;
    std::int32_t differ = 0;  // usual: one cell (the grid step is 0.5 m, a tile a few cm)
    for (int k = 1; k < kN; ++k) differ |= cell[k] ^ cell[0];  // (vectorises, unlike &= ==)
    if (differ == 0) {  // the 4 samples once, and a loop that vectorises
      const float* row = samples + cell[0];
      const float s00 = row[0], s10 = row[1], s01 = row[g.nu], s11 = row[g.nu + 1];
      for (int k = 0; k < kN; ++k) {
        const float a = s00 + (s10 - s00) * fx[k];
        const float b = s01 + (s11 - s01) * fx[k];
        out[k] = a + (b - a) * fy[k];
      }
      return;
    }
    for (int k = 0; k < kN; ++k) {
      const float* row = samples + cell[k];
      const float a = row[0] + (row[1] - row[0]) * fx[k];
      const float b = row[g.nu] + (row[g.nu + 1] - row[g.nu]) * fx[k];
      out[k] = a + (b - a) * fy[k];
    }
  }

 private:
  struct FaceGrid {
    std::uint32_t offset = 0;  // into samples_
    std::int32_t nu = 2, nv = 2;
    float inv_step_u = 1.0f, inv_step_v = 1.0f;
  };
  float Interpolate(const FaceGrid& g, float u, float v) const;

  std::vector<FaceGrid> grids_;  // 6 per box
  std::vector<float> samples_;
};

// Inline: called once per pixel.
inline float LightMap::At(std::uint32_t box, const FaceCoords& c) const {
  return Interpolate(grids_[6 * box + static_cast<std::uint32_t>(c.face)], c.u, c.v);
}

inline float LightMap::Interpolate(const FaceGrid& g, float u, float v) const {
  const float x = std::clamp(u * g.inv_step_u, 0.0f, static_cast<float>(g.nu - 1));
  const float y = std::clamp(v * g.inv_step_v, 0.0f, static_cast<float>(g.nv - 1));
  const std::int32_t i = std::min(static_cast<std::int32_t>(x), g.nu - 2);
  const std::int32_t j = std::min(static_cast<std::int32_t>(y), g.nv - 2);
  const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
  const float* row = samples_.data() + g.offset + static_cast<std::uint32_t>(j * g.nu + i);
  const float a = row[0] + (row[1] - row[0]) * fx;
  const float b = row[g.nu] + (row[g.nu + 1] - row[g.nu]) * fx;
  return a + (b - a) * fy;
}

}  // namespace evermap::sim::render
