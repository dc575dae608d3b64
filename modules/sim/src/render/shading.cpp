#include "render/shading.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "render/embree_scene.h"

namespace evermap::sim::render {
namespace {

std::array<std::uint8_t, kSrgbTableSize + 1> MakeSrgbTable() {
  std::array<std::uint8_t, kSrgbTableSize + 1> t{};
  for (int i = 0; i <= kSrgbTableSize; ++i) {
    const double x = static_cast<double>(i) / kSrgbTableSize;
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
  }
  return t;
}

}  // namespace

const std::array<std::uint8_t, kSrgbTableSize + 1> kSrgbTable = MakeSrgbTable();

std::vector<BoxFrame> Shader::Frames(const Scene& scene) {
  std::vector<BoxFrame> frames;
  frames.reserve(scene.boxes.size());
  for (const Box& b : scene.boxes) frames.emplace_back(b);
  return frames;
}

Shader::Shader(const Scene& scene) : frames_(Frames(scene)), light_(frames_, scene.lighting) {
  materials_.reserve(scene.boxes.size());
  object_ids_.reserve(scene.boxes.size());
  for (const Box& b : scene.boxes) {
    materials_.push_back(PrepareMaterial(b.material));
    object_ids_.push_back(b.object_id);
  }
  const Rgb day(0.85f, 0.92f, 1.0f), night(0.015f, 0.02f, 0.04f);
  pane_colour_ = night + (day - night) * std::clamp(scene.lighting.daylight, 0.0f, 1.0f);
}

void Shader::ShadeTile(const TileHits& hits, Rgb* out) const {
  constexpr int kN = TileHits::kLanes;
  const std::uint32_t prim = hits.prim[0];
  bool one_face = prim != kNoPrim;
  for (int k = 0; k < kN; ++k) one_face &= hits.valid[k] && hits.prim[k] == prim;
  if (!one_face) {  // mixed tile (an edge): lane by lane
    for (int k = 0; k < kN; ++k) {
      const bool hit = hits.valid[k] && hits.prim[k] != kNoPrim;
      out[k] = hit ? Shade(hits.prim[k], Eigen::Vector3f(hits.x[k], hits.y[k], hits.z[k])) : Rgb::Zero();
    }
    return;
  }
  const std::uint32_t box = prim / 6;
  const int face = static_cast<int>(prim % 6);
  alignas(64) float u[kN], v[kN], light[kN];
  FaceCoords c;
  frames_[box].CoordsN<kN>(hits.x, hits.y, hits.z, face, u, v, &c);
  light_.AtN<kN>(box, face, u, v, light);
  SurfaceSample samples[kN];
  EvaluateTextureN(materials_[box], c, u, v, kN, samples);
  for (int k = 0; k < kN; ++k) out[k] = Lit(samples[k], light[k]);
}

}  // namespace evermap::sim::render
