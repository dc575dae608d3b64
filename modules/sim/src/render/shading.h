// Shading of a ray hit: texture albedo (textures.h) times the light at the
// hit (light_map.h), then sRGB encoding to 8-bit BGR. Window panes ignore the
// light and emit bluish-white scaled by the daylight over a dark night-sky
// colour. Colour = min(1, albedo * light) per channel.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "evermap/sim/scene.h"
#include "render/box_geometry.h"
#include "render/light_map.h"
#include "render/textures.h"
#include "render/tile_hits.h"

namespace evermap::sim::render {

class Shader {
 public:
  explicit Shader(const Scene& scene);

  // Linear colour of the hit of primitive `prim` (box = prim / 6,
  // face = prim % 6) at world point p.
  Rgb Shade(std::uint32_t prim, const Eigen::Vector3f& p) const;

  // Shade() of every valid lane of a tile that has a hit, into out[k];
  // black for the other lanes. Same values as Shade() lane by lane, faster:
  // the lanes on one face are shaded together.
  void ShadeTile(const TileHits& hits, Rgb* out) const;

  // Box::object_id of the box a primitive belongs to.
  std::uint32_t ObjectId(std::uint32_t prim) const { return object_ids_[prim / 6]; }

 private:
  static std::vector<BoxFrame> Frames(const Scene& scene);

  // Shade() of n <= TileHits::kLanes points (x[k], y[k], z[k]) on face
  // prim into out[k]; all kLanes entries of x, y, z must be finite points.
  void ShadeFace(std::uint32_t prim, const float* x, const float* y, const float* z, int n, Rgb* out) const;

  // The light of a textured sample: windows panes glow, the rest is lit.
  Rgb Lit(const SurfaceSample& s, float light) const {
    return s.window_pane ? pane_colour_ : (s.albedo * light).cwiseMin(1.0f);
  }

  std::vector<BoxFrame> frames_;
  std::vector<PreparedMaterial> materials_;
  std::vector<std::uint32_t> object_ids_;
  LightMap light_;
  Rgb pane_colour_;
};

// Inline: called once per pixel.
inline Rgb Shader::Shade(std::uint32_t prim, const Eigen::Vector3f& p) const {
  const std::uint32_t box = prim / 6;
  const int face = static_cast<int>(prim % 6);
  const FaceCoords c = frames_[box].Coords(p, face);
  const SurfaceSample s = EvaluateTexture(materials_[box], c);
  if (s.window_pane) return pane_colour_;
  return Lit(s, light_.At(box, c));
}

// sRGB 8-bit encoding of a linear value (clamped to [0, 1]) by table.
inline constexpr int kSrgbTableSize = 4096;
extern const std::array<std::uint8_t, kSrgbTableSize + 1> kSrgbTable;
inline std::uint8_t EncodeSrgb(float linear) {
  const float x = std::min(std::max(linear, 0.0f), 1.0f) * static_cast<float>(kSrgbTableSize) + 0.5f;
  return kSrgbTable[static_cast<unsigned>(static_cast<int>(x))];
}

// Writes n linear colours as 3 bytes each, R, G, B (EncodeSrgb per
// channel, in a loop that vectorises but the table look-up).
static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb arrays are packed floats");
inline void EncodeSrgbN(const Rgb* colours, int n, std::uint8_t* rgb) {
  const float* linear = colours[0].data();
  constexpr int kMax = 3 * 16;
  std::int32_t index[kMax];
  const int m = std::min(3 * n, kMax);
  for (int i = 0; i < m; ++i) {
    const float x = std::min(std::max(linear[i], 0.0f), 1.0f) * static_cast<float>(kSrgbTableSize) + 0.5f;
    index[i] = static_cast<std::int32_t>(x);
  }
  for (int i = 0; i < m; ++i) rgb[i] = kSrgbTable[static_cast<unsigned>(index[i])];
}

// Writes a linear colour as 3 bytes B, G, R.
inline void StoreBgr(const Rgb& c, std::uint8_t* bgr) {
  bgr[0] = EncodeSrgb(c.z());
  bgr[1] = EncodeSrgb(c.y());
  bgr[2] = EncodeSrgb(c.x());
}

}  // namespace evermap::sim::render
