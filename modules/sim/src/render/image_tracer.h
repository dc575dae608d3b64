// Casts one ray per pixel of a BearingTable from a camera pose, in packets
// of 16 over 4 x 4 pixel tiles (coherent rays share BVH traversal), and hands
// every packet's hits (tile_hits.h) to a callback:
//   on_tile(const TileHits& hits)
// Deterministic: the traversal order and arithmetic are fixed. The per-lane
// loops here are written to vectorise.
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
  for (int v0 = 0; v0 < rays.height; v0 += 4) {
    for (int u0 = 0; u0 < rays.width; u0 += 4) {
      // Lanes off the image (partial tiles at the right and bottom edges)
      // trace pixel 0 and are masked out.
      for (int k = 0; k < 16; ++k) {
        const int u = u0 + (k & 3), v = v0 + (k >> 2);
        hits.valid[k] = u < rays.width && v < rays.height;
        valid[k] = hits.valid[k] ? -1 : 0;
        hits.pixel[k] = hits.valid[k] ? static_cast<std::size_t>(v) * w + static_cast<std::size_t>(u) : 0;
      }
      for (int row = 0; row < 4; ++row) {
        // A full row's 4 pixels are consecutive in the table: contiguous
        // loads let this loop vectorise.
        const std::size_t* px = hits.pixel + 4 * row;
        const bool full_row = hits.valid[4 * row + 3];
        const float* bx = full_row ? rays.x.data() + px[0] : nullptr;
        const float* by = full_row ? rays.y.data() + px[0] : nullptr;
        const float* bz = full_row ? rays.z.data() + px[0] : nullptr;
        float* dx = packet.ray.dir_x + 4 * row;
        float* dy = packet.ray.dir_y + 4 * row;
        float* dz = packet.ray.dir_z + 4 * row;
        if (full_row) {
          for (int j = 0; j < 4; ++j) {
            dx[j] = r00 * bx[j] + r01 * by[j] + r02 * bz[j];
            dy[j] = r10 * bx[j] + r11 * by[j] + r12 * bz[j];
            dz[j] = r20 * bx[j] + r21 * by[j] + r22 * bz[j];
          }
        } else {
          for (int j = 0; j < 4; ++j) {
            const float x = rays.x[px[j]], y = rays.y[px[j]], z = rays.z[px[j]];
            dx[j] = r00 * x + r01 * y + r02 * z;
            dy[j] = r10 * x + r11 * y + r12 * z;
            dz[j] = r20 * x + r21 * y + r22 * z;
          }
        }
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
