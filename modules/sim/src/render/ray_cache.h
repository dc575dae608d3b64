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

// Unit bearings in the camera body frame, row-major (index v * width + u),
// structure of arrays.
struct BearingTable {
  int width = 0;
  int height = 0;
  std::vector<float> x, y, z;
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
