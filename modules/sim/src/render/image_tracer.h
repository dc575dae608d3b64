// Casts one ray per pixel of a BearingTable from a camera pose, in packets
// of 16 over 4 x 4 pixel tiles (coherent rays share BVH traversal), and hands
// every pixel's hit to a callback:
//   on_hit(std::size_t pixel, std::uint32_t prim, float t, const float* dir)
// pixel = v * width + u; prim = kNoPrim for no hit; t = range (the bearings
// are unit); dir = world-frame unit direction (3 floats). Deterministic:
// the traversal order and arithmetic are fixed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <Eigen/Geometry>

#include "render/embree_scene.h"
#include "render/ray_cache.h"

namespace evermap::sim::render {

template <class OnHit>
void TraceImage(const EmbreeScene& scene, const BearingTable& rays, const Eigen::Isometry3d& pose,
                float t_far, OnHit&& on_hit) {
  const Eigen::Matrix3f r = pose.rotation().cast<float>();
  const Eigen::Vector3f o = pose.translation().cast<float>();
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];  // rtcIntersect16 needs a 64-byte aligned mask
  std::size_t pixel[16];
  const auto w = static_cast<std::size_t>(rays.width);
  // Embree only writes tfar and the hit: the per-ray constants are set once.
  for (int k = 0; k < 16; ++k) {
    packet.ray.org_x[k] = o.x();
    packet.ray.org_y[k] = o.y();
    packet.ray.org_z[k] = o.z();
    packet.ray.tnear[k] = 0.0f;
    packet.ray.time[k] = 0.0f;
    packet.ray.mask[k] = 0xFFFFFFFFU;
    packet.ray.id[k] = static_cast<unsigned>(k);
    packet.ray.flags[k] = 0;
  }
  for (int v0 = 0; v0 < rays.height; v0 += 4) {
    for (int u0 = 0; u0 < rays.width; u0 += 4) {
      for (int k = 0; k < 16; ++k) {
        const int u = u0 + (k & 3), v = v0 + (k >> 2);
        valid[k] = (u < rays.width && v < rays.height) ? -1 : 0;
        const std::size_t i = valid[k] ? static_cast<std::size_t>(v) * w + static_cast<std::size_t>(u) : 0;
        pixel[k] = i;
        const float bx = rays.x[i], by = rays.y[i], bz = rays.z[i];
        packet.ray.dir_x[k] = r(0, 0) * bx + r(0, 1) * by + r(0, 2) * bz;
        packet.ray.dir_y[k] = r(1, 0) * bx + r(1, 1) * by + r(1, 2) * bz;
        packet.ray.dir_z[k] = r(2, 0) * bx + r(2, 1) * by + r(2, 2) * bz;
        packet.ray.tfar[k] = t_far;
      }
      scene.Intersect16(valid, packet, /*coherent=*/true);
      for (int k = 0; k < 16; ++k) {
        if (!valid[k]) continue;
        const float dir[3] = {packet.ray.dir_x[k], packet.ray.dir_y[k], packet.ray.dir_z[k]};
        on_hit(pixel[k], packet.hit.primID[k], packet.ray.tfar[k], dir);
      }
    }
  }
}

}  // namespace evermap::sim::render
