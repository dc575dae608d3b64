// Internal to the textures: one function per Texture family and the small
// shape helpers they share. See textures.h for the contract.
#pragma once

#include <algorithm>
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

// Surfaces (textures_surfaces.cpp).
Rgb Paint(const Material& m, const FaceCoords& c);
Rgb Wood(const Material& m, const FaceCoords& c);
Rgb Fabric(const Material& m, const FaceCoords& c);
Rgb Carpet(const Material& m, const FaceCoords& c);
Rgb Ceiling(const Material& m, const FaceCoords& c);
Rgb Metal(const Material& m, const FaceCoords& c);
Rgb Skin(const Material& m, const FaceCoords& c);

// Objects (textures_objects.cpp).
Rgb Books(const Material& m, const FaceCoords& c);
Rgb Poster(const Material& m, const FaceCoords& c);
SurfaceSample Window(const Material& m, const FaceCoords& c);
Rgb Screen(const Material& m, const FaceCoords& c);
Rgb Foliage(const Material& m, const FaceCoords& c);
Rgb Cardboard(const Material& m, const FaceCoords& c);

}  // namespace evermap::sim::render::patterns
