// Per-camera ray directions, computed once and shared: the body-frame unit
// bearing of every pixel of a panorama (from vision::EquirectCamera, the one
// pixel <-> bearing conversion) or of a pinhole camera (renderer.h
// convention). Frames only rotate them by the pose.
//
// RayCache is thread-safe; it keeps the few most recently used cameras.
// Renderers share one process-wide cache (a pure memo: a table depends only
// on the camera), since worlds create a Renderer per scene and a 1024 x 320
// table costs ~30 ms of trigonometry.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "evermap/sim/renderer.h"
#include "evermap/vision/equirect_camera.h"

namespace evermap::sim::render {

// Unit bearings in the camera body frame, in the 4 x 4 pixel tiles that
// TraceImage casts as one packet, so a packet's bearings are one contiguous
// 192-byte block: tiles row-major over the image, each tile x[16], y[16],
// z[16], lane k = pixel (4 tu + k % 4, 4 tv + k / 4). Lanes off the image
// (partial tiles at the right and bottom) are zero.
struct BearingTable {
  static constexpr int kTile = 4;
  static constexpr int kLanes = kTile * kTile;
  int width = 0;
  int height = 0;
  std::vector<float> tiles;

  int TilesU() const { return (width + kTile - 1) / kTile; }
  int TilesV() const { return (height + kTile - 1) / kTile; }
  // The 3 x kLanes bearings of tile (tu, tv).
  const float* Tile(int tu, int tv) const { return tiles.data() + TileOffset(tu, tv); }
  float* Tile(int tu, int tv) { return tiles.data() + TileOffset(tu, tv); }

 private:
  std::size_t TileOffset(int tu, int tv) const {
    return static_cast<std::size_t>(3 * kLanes) * static_cast<std::size_t>(tv * TilesU() + tu);
  }
};

BearingTable MakePanoramaBearings(const vision::EquirectCamera& camera);
BearingTable MakePinholeBearings(const PinholeCamera& camera);

class RayCache {
 public:
  std::shared_ptr<const BearingTable> Panorama(const vision::EquirectCamera& camera) const;
  std::shared_ptr<const BearingTable> Pinhole(const PinholeCamera& camera) const;

 private:
  static constexpr std::size_t kCapacity = 4;  // per camera kind
  template <class Camera>
  struct Entry {
    Camera camera;
    std::shared_ptr<const BearingTable> table;
  };
  mutable std::mutex mutex_;
  mutable std::vector<Entry<vision::EquirectCamera>> panoramas_;
  mutable std::vector<Entry<PinholeCamera>> pinholes_;
};

// The process-wide cache used by every Renderer.
const RayCache& SharedRayCache();

}  // namespace evermap::sim::render
