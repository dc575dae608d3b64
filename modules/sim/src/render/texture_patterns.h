// Internal to the textures: one function per Texture family and the small
// shape helpers they share. See textures.h for the contract.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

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

// Surfaces (textures_surfaces.cpp).
Rgb Paint(const PreparedMaterial& p, const FaceCoords& c);
Rgb Wood(const PreparedMaterial& p, const FaceCoords& c);
Rgb Fabric(const PreparedMaterial& p, const FaceCoords& c);
Rgb Carpet(const PreparedMaterial& p, const FaceCoords& c);
Rgb Ceiling(const PreparedMaterial& p, const FaceCoords& c);
Rgb Metal(const PreparedMaterial& p, const FaceCoords& c);
Rgb Skin(const PreparedMaterial& p, const FaceCoords& c);

// Objects (textures_objects.cpp).
Rgb Books(const PreparedMaterial& p, const FaceCoords& c);
Rgb Poster(const PreparedMaterial& p, const FaceCoords& c);
SurfaceSample Window(const PreparedMaterial& p, const FaceCoords& c);
Rgb Screen(const PreparedMaterial& p, const FaceCoords& c);
Rgb Foliage(const PreparedMaterial& p, const FaceCoords& c);
Rgb Cardboard(const PreparedMaterial& p, const FaceCoords& c);

}  // namespace evermap::sim::render::patterns
