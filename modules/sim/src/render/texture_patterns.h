// Internal to the textures: one function per Texture family and the small
// shape helpers they share. See textures.h for the contract.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <type_traits>

#include "render/noise.h"
#include "render/textures.h"

namespace evermap::sim::render::patterns {

// A saturated, varied palette (linear RGB) for books, posters and labels.
// Inline: looked up per pixel of books and posters.
inline Rgb PaletteColour(std::uint32_t h) {
  static constexpr std::array<std::array<float, 3>, 14> kPalette = {{
      {0.60f, 0.05f, 0.04f},  // red
      {0.04f, 0.12f, 0.45f},  // blue
      {0.05f, 0.32f, 0.08f},  // green
      {0.75f, 0.55f, 0.05f},  // ochre
      {0.02f, 0.02f, 0.02f},  // black
      {0.80f, 0.78f, 0.70f},  // cream
      {0.35f, 0.06f, 0.30f},  // purple
      {0.70f, 0.25f, 0.02f},  // orange
      {0.04f, 0.30f, 0.35f},  // teal
      {0.25f, 0.12f, 0.05f},  // brown
      {0.45f, 0.45f, 0.48f},  // grey
      {0.85f, 0.70f, 0.10f},  // yellow
      {0.12f, 0.05f, 0.02f},  // dark brown
      {0.55f, 0.30f, 0.35f},  // rose
  }};
  const auto& p = kPalette[h % kPalette.size()];
  return {p[0], p[1], p[2]};
}

inline float Clamp01(float x) { return std::min(1.0f, std::max(0.0f, x)); }

inline bool InRect(float u, float v, float u0, float v0, float u1, float v1) {
  return u >= u0 && u < u1 && v >= v0 && v < v1;
}

inline bool InEllipse(float du, float dv, float ru, float rv) {
  return (du * du) / (ru * ru) + (dv * dv) / (rv * rv) < 1.0f;
}

// The per-material parts of PrepareMaterial() (textures_objects.cpp).
std::uint32_t PosterSeed(std::uint32_t seed);
Rgb PosterBackground(const Material& m);
std::array<PreparedMaterial::ScreenWindow, 2> ScreenWindows(std::uint32_t seed);
std::uint8_t LabelFaces(std::uint32_t seed);

// Runs a per-point pattern over n points (u[k], v[k]) of one face into
// out[k] (EvaluateTextureN). Each texture's file keeps its per-point
// pattern internal and exports only the loop (the *N functions below), so
// the pattern inlines into it: no call per pixel, and the per-material
// loads are hoisted.
template <class Pattern>
void Sweep(const Pattern& pattern, const PreparedMaterial& p, FaceCoords c, const float* u, const float* v, int n,
           SurfaceSample* out) {
  for (int k = 0; k < n; ++k) {
    c.u = u[k];
    c.v = v[k];
    if constexpr (std::is_same_v<decltype(pattern(p, c)), SurfaceSample>) {
      out[k] = pattern(p, c);
    } else {
      out[k] = SurfaceSample{pattern(p, c), false};
    }
  }
}

// Values keyed by a lattice cell (a, b), remembered over one tile's points:
// a tile spans a few cm, so its points share a handful of cells (book,
// ceiling tile, ...) and each cell's hashes are computed once. Up to N cells
// are kept; further ones are computed on every call. make(a, b) must be a
// pure function of the cell, so the values do not depend on the memo.
template <class V, int N>
class CellMemo {
 public:
  template <class Make>
  V Get(std::int32_t a, std::int32_t b, const Make& make) {
    for (int j = 0; j < count_; ++j) {
      if (a_[j] == a && b_[j] == b) return values_[j];
    }
    const V value = make(a, b);
    if (count_ < N) {
      a_[count_] = a;
      b_[count_] = b;
      values_[count_] = value;
      ++count_;
    }
    return value;
  }

 private:
  int count_ = 0;
  std::int32_t a_[N];
  std::int32_t b_[N];
  V values_[N];
};

// ValueNoiseMixed (noise.h) with the lattice corners' hashes remembered over
// a tile: the same arithmetic, so the same values.
struct NoiseCorners {
  float a, b, c, d;
};
using NoiseMemo = CellMemo<NoiseCorners, 4>;

inline float ValueNoiseMemo(NoiseMemo& memo, std::uint32_t ms, float x, float y) {
  const std::int32_t ix = FloorInt(x);
  const std::int32_t iy = FloorInt(y);
  const float fx = Smooth(x - static_cast<float>(ix));
  const float fy = Smooth(y - static_cast<float>(iy));
  const NoiseCorners q = memo.Get(ix, iy, [ms](std::int32_t i, std::int32_t j) {
    return NoiseCorners{Unit(HashMixed(ms, i, j)), Unit(HashMixed(ms, i + 1, j)), Unit(HashMixed(ms, i, j + 1)),
                        Unit(HashMixed(ms, i + 1, j + 1))};
  });
  const float ab = q.a + (q.b - q.a) * fx;
  return ab + ((q.c + (q.d - q.c) * fx) - ab) * fy;
}

// Surfaces (textures_surfaces.cpp).
void PaintN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void WoodN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void FabricN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void CarpetN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void CeilingN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void MetalN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void SkinN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);

// Objects (textures_objects.cpp).
void BooksN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void PosterN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void WindowN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void ScreenN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void FoliageN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
void CardboardN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);

}  // namespace evermap::sim::render::patterns
