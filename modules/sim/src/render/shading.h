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

namespace evermap::sim::render {

class Shader {
 public:
  explicit Shader(const Scene& scene);

  // Linear colour of the hit of primitive `prim` (box = prim / 6,
  // face = prim % 6) at world point p.
  Rgb Shade(std::uint32_t prim, const Eigen::Vector3f& p) const;

  // Box::object_id of the box a primitive belongs to.
  std::uint32_t ObjectId(std::uint32_t prim) const { return object_ids_[prim / 6]; }

 private:
  static std::vector<BoxFrame> Frames(const Scene& scene);

  std::vector<BoxFrame> frames_;
  std::vector<Material> materials_;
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
  return (s.albedo * light_.At(box, c)).cwiseMin(1.0f);
}

// sRGB 8-bit encoding of a linear value (clamped to [0, 1]) by table.
inline constexpr int kSrgbTableSize = 4096;
extern const std::array<std::uint8_t, kSrgbTableSize + 1> kSrgbTable;
inline std::uint8_t EncodeSrgb(float linear) {
  const float x = std::min(std::max(linear, 0.0f), 1.0f) * static_cast<float>(kSrgbTableSize) + 0.5f;
  return kSrgbTable[static_cast<unsigned>(static_cast<int>(x))];
}

// Writes a linear colour as 3 bytes B, G, R.
inline void StoreBgr(const Rgb& c, std::uint8_t* bgr) {
  bgr[0] = EncodeSrgb(c.z());
  bgr[1] = EncodeSrgb(c.y());
  bgr[2] = EncodeSrgb(c.x());
}

}  // namespace evermap::sim::render
