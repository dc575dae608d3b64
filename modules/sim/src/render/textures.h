// Procedural textures (scene.h Texture): the albedo of a surface point as a
// pure function of (material, face coordinates in metres), so a pattern is
// fixed to its object and looks the same from every viewpoint and run.
//
// Patterns favour crisp shapes over noise and keep every feature >= ~1-2 cm:
// at 1024 px over 360 deg a pixel at 3 m is ~1.8 cm wide, and per-pixel noise
// would alias and give corner features that flicker when the camera moves.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "evermap/sim/scene.h"
#include "render/box_geometry.h"

namespace evermap::sim::render {

using Rgb = Eigen::Vector3f;  // linear RGB

struct SurfaceSample {
  Rgb albedo{0.5f, 0.5f, 0.5f};
  bool window_pane = false;  // emissive glass: its brightness comes from the daylight
};

// A Material plus everything its texture derives from the material alone
// (mixed hash seeds, a poster's background, a screen's windows, which
// parcel faces carry a label). The shader prepares one per box, so the
// per-pixel code does not recompute these per pixel; the values are the
// same as computing them inline, so images do not change.
struct PreparedMaterial {
  // A screen's application window (Screen texture).
  struct ScreenWindow {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // in bezel-relative [0, 1] units
    Rgb title{0, 0, 0};
    std::uint32_t text_seed = 0;  // mixed seed of the per-row text lengths
  };
  Material m;
  std::uint32_t seed_mix = 0;  // Mix32(m.seed)
  std::uint32_t aux_mix = 0;   // mixed seed of the texture's second pattern (see PrepareMaterial)
  Rgb background{0, 0, 0};     // Poster
  std::array<ScreenWindow, 2> windows{};
  std::uint8_t label_faces = 0;  // Cardboard: bit f set if side face f has a label
};

PreparedMaterial PrepareMaterial(const Material& material);

// Albedo (and pane flag) of `material` at face coordinates `c`: >= 0 per
// channel, about [0, 1] for albedos in [0, 1] (the shader clamps).
SurfaceSample EvaluateTexture(const PreparedMaterial& material, const FaceCoords& c);

// EvaluateTexture() at n points (u[k], v[k]) of one face (`face` gives its
// extent and index; its u, v are ignored), into out[k]: the texture is
// dispatched once for all of them.
void EvaluateTextureN(const PreparedMaterial& material, const FaceCoords& face, const float* u, const float* v,
                      int n, SurfaceSample* out);

}  // namespace evermap::sim::render
