// Procedural textures (scene.h Texture): the albedo of a surface point as a
// pure function of (material, face coordinates in metres), so a pattern is
// fixed to its object and looks the same from every viewpoint and run.
//
// Patterns favour crisp shapes over noise and keep every feature >= ~1-2 cm:
// at 1024 px over 360 deg a pixel at 3 m is ~1.8 cm wide, and per-pixel noise
// would alias and give corner features that flicker when the camera moves.
#pragma once

#include <Eigen/Core>

#include "evermap/sim/scene.h"
#include "render/box_geometry.h"

namespace evermap::sim::render {

using Rgb = Eigen::Vector3f;  // linear RGB

struct SurfaceSample {
  Rgb albedo{0.5f, 0.5f, 0.5f};
  bool window_pane = false;  // emissive glass: its brightness comes from the daylight
};

// Albedo (and pane flag) of `material` at face coordinates `c`: >= 0 per
// channel, about [0, 1] for albedos in [0, 1] (the shader clamps).
SurfaceSample EvaluateTexture(const Material& material, const FaceCoords& c);

}  // namespace evermap::sim::render
