// The hits of one 4 x 4 pixel packet (image_tracer.h), the unit in which
// the renderer shades: a tile whose lanes all hit one face is shaded with
// the face's constants looked up once and loops that vectorise.
#pragma once

#include <cstddef>
#include <cstdint>

namespace evermap::sim::render {

struct TileHits {
  static constexpr int kLanes = 16;
  std::size_t pixel[kLanes];  // v * width + u
  bool valid[kLanes];         // false: lane off the image, ignore it
  const std::uint32_t* prim;  // kLanes primitive ids, kNoPrim for no hit
  const float* t;             // kLanes ranges along the unit bearings
  const float* bearing_x;     // kLanes body-frame bearing x (a pinhole's optical axis)
  alignas(64) float x[kLanes];  // world hit point (meaningless without a hit)
  alignas(64) float y[kLanes];
  alignas(64) float z[kLanes];
};

}  // namespace evermap::sim::render
