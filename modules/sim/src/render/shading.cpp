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
  std::uint32_t differ = 0;  // (vectorises)
  int invalid = 0;
  for (int k = 0; k < kN; ++k) {
    differ |= hits.prim[k] ^ prim;
    invalid |= hits.valid[k] ? 0 : 1;
  }
  if (prim != kNoPrim && differ == 0 && invalid == 0) {
    ShadeFace(prim, hits.x, hits.y, hits.z, kN, out);
    return;
  }
  // A mixed tile (an edge): the lanes of each face together, a face's
  // points packed at the front and the rest of the packet filled with its
  // first point (so every lane's coordinates are finite).
  bool pending[kN];
  for (int k = 0; k < kN; ++k) {
    pending[k] = hits.valid[k] && hits.prim[k] != kNoPrim;
    if (!pending[k]) out[k] = Rgb::Zero();
  }
  for (int k0 = 0; k0 < kN; ++k0) {
    if (!pending[k0]) continue;
    const std::uint32_t face_prim = hits.prim[k0];
    alignas(64) float x[kN], y[kN], z[kN];
    int lanes[kN];
    int n = 0;
    for (int k = k0; k < kN; ++k) {
      if (!pending[k] || hits.prim[k] != face_prim) continue;
      pending[k] = false;
      lanes[n] = k;
      x[n] = hits.x[k];
      y[n] = hits.y[k];
      z[n] = hits.z[k];
      ++n;
    }
    if (n == 1) {
      out[k0] = Shade(face_prim, Eigen::Vector3f(x[0], y[0], z[0]));
      continue;
    }
    for (int k = n; k < kN; ++k) {
      x[k] = x[0];
      y[k] = y[0];
      z[k] = z[0];
    }
    Rgb colours[kN];
    ShadeFace(face_prim, x, y, z, n, colours);
    for (int j = 0; j < n; ++j) out[lanes[j]] = colours[j];
  }
}

void Shader::ShadeFace(std::uint32_t prim, const float* x, const float* y, const float* z, int n, Rgb* out) const {
  constexpr int kN = TileHits::kLanes;
  const std::uint32_t box = prim / 6;
  const int face = static_cast<int>(prim % 6);
  alignas(64) float u[kN], v[kN], light[kN];
  FaceCoords c;
  frames_[box].CoordsN<kN>(x, y, z, face, u, v, &c);
  light_.AtN<kN>(box, face, u, v, light);
  SurfaceSample samples[kN];
  EvaluateTextureN(materials_[box], c, u, v, n, samples);
  for (int k = 0; k < n; ++k) out[k] = Lit(samples[k], light[k]);
}

}  // namespace evermap::sim::render
