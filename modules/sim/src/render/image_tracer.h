// Casts one ray per pixel of a BearingTable from a camera pose, in packets
// of 16 over 4 x 4 pixel tiles (coherent rays share BVH traversal), and hands
// every packet's hits (tile_hits.h) to a callback:
//   on_tile(const TileHits& hits)
// Deterministic: the traversal order and arithmetic are fixed. The per-lane
// loops here are written to vectorise. Lanes off the image (partial tiles)
// have zero bearings and are masked out.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <Eigen/Geometry>

#include "render/embree_scene.h"
#include "render/ray_cache.h"
#include "render/tile_hits.h"

namespace evermap::sim::render {

template <class OnTile>
void TraceImage(const EmbreeScene& scene, const BearingTable& rays, const Eigen::Isometry3d& pose,
                float t_far, OnTile&& on_tile) {
  const Eigen::Matrix3f r = pose.rotation().cast<float>();
  const Eigen::Vector3f o = pose.translation().cast<float>();
  const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2);
  const float r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const float r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];  // rtcIntersect16 needs a 64-byte aligned mask
  TileHits hits;
  hits.prim = packet.hit.primID;
  hits.t = packet.ray.tfar;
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
  static_assert(BearingTable::kLanes == 16, "one packet per bearing tile");
  for (int tv = 0; tv < rays.TilesV(); ++tv) {
    for (int tu = 0; tu < rays.TilesU(); ++tu) {
      const int u0 = 4 * tu, v0 = 4 * tv;
      if (u0 + 4 <= rays.width && v0 + 4 <= rays.height) {  // interior tile: all lanes on the image
        const std::size_t first = static_cast<std::size_t>(v0) * w + static_cast<std::size_t>(u0);
        for (int k = 0; k < 16; ++k) {
          hits.valid[k] = true;
          valid[k] = -1;
          hits.pixel[k] = first + static_cast<std::size_t>(k >> 2) * w + static_cast<std::size_t>(k & 3);
        }
      } else {
        for (int k = 0; k < 16; ++k) {
          const int u = u0 + (k & 3), v = v0 + (k >> 2);
          hits.valid[k] = u < rays.width && v < rays.height;
          valid[k] = hits.valid[k] ? -1 : 0;
          hits.pixel[k] = hits.valid[k] ? static_cast<std::size_t>(v) * w + static_cast<std::size_t>(u) : 0;
        }
      }
      const float* bx = rays.Tile(tu, tv);
      const float* by = bx + 16;
      const float* bz = bx + 32;
      hits.bearing_x = bx;
      for (int k = 0; k < 16; ++k) {
        packet.ray.dir_x[k] = r00 * bx[k] + r01 * by[k] + r02 * bz[k];
        packet.ray.dir_y[k] = r10 * bx[k] + r11 * by[k] + r12 * bz[k];
        packet.ray.dir_z[k] = r20 * bx[k] + r21 * by[k] + r22 * bz[k];
      }
      for (int k = 0; k < 16; ++k) packet.ray.tfar[k] = t_far;
      scene.Intersect16(valid, packet, /*coherent=*/true);
      for (int k = 0; k < 16; ++k) {
        const float t = packet.ray.tfar[k];
        hits.x[k] = o.x() + t * packet.ray.dir_x[k];
        hits.y[k] = o.y() + t * packet.ray.dir_y[k];
        hits.z[k] = o.z() + t * packet.ray.dir_z[k];
      }
      on_tile(static_cast<const TileHits&>(hits));
    }
  }
}

}  // namespace evermap::sim::render
