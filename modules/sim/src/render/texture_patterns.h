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
Rgb PaletteColour(std::uint32_t h);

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
// out[k] (EvaluateTextureN). Instantiated next to each pattern (the *N
// functions below), so the pattern inlines into the loop: no call per
// pixel, and the per-material loads are hoisted.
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

// Surfaces (textures_surfaces.cpp).
Rgb Paint(const PreparedMaterial& p, const FaceCoords& c);
void PaintN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Wood(const PreparedMaterial& p, const FaceCoords& c);
void WoodN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Fabric(const PreparedMaterial& p, const FaceCoords& c);
void FabricN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Carpet(const PreparedMaterial& p, const FaceCoords& c);
void CarpetN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Ceiling(const PreparedMaterial& p, const FaceCoords& c);
void CeilingN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Metal(const PreparedMaterial& p, const FaceCoords& c);
void MetalN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Skin(const PreparedMaterial& p, const FaceCoords& c);
void SkinN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);

// Objects (textures_objects.cpp).
Rgb Books(const PreparedMaterial& p, const FaceCoords& c);
void BooksN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Poster(const PreparedMaterial& p, const FaceCoords& c);
void PosterN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
SurfaceSample Window(const PreparedMaterial& p, const FaceCoords& c);
void WindowN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Screen(const PreparedMaterial& p, const FaceCoords& c);
void ScreenN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Foliage(const PreparedMaterial& p, const FaceCoords& c);
void FoliageN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);
Rgb Cardboard(const PreparedMaterial& p, const FaceCoords& c);
void CardboardN(const PreparedMaterial& p, const FaceCoords& c, const float* u, const float* v, int n, SurfaceSample* out);

}  // namespace evermap::sim::render::patterns
