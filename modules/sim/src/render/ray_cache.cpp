#include "render/ray_cache.h"

#include <utility>

namespace evermap::sim::render {
namespace {

bool SameCamera(const vision::EquirectCamera& a, const vision::EquirectCamera& b) { return a == b; }

bool SameCamera(const PinholeCamera& a, const PinholeCamera& b) { return a == b; }

BearingTable Allocate(int width, int height) {
  BearingTable t;
  t.width = width;
  t.height = height;
  const auto tiles = static_cast<std::size_t>(t.TilesU()) * static_cast<std::size_t>(t.TilesV());
  t.tiles.assign(tiles * 3 * BearingTable::kLanes, 0.0f);
  return t;
}

void Set(BearingTable& t, int u, int v, const Eigen::Vector3d& b) {
  constexpr int kTile = BearingTable::kTile, kLanes = BearingTable::kLanes;
  float* tile = t.Tile(u / kTile, v / kTile);
  const int lane = (v % kTile) * kTile + u % kTile;
  tile[lane] = static_cast<float>(b.x());
  tile[kLanes + lane] = static_cast<float>(b.y());
  tile[2 * kLanes + lane] = static_cast<float>(b.z());
}

// Finds or builds the table of `camera` in `entries` (most recent last).
template <class Camera, class Entries, class Make>
std::shared_ptr<const BearingTable> Lookup(std::mutex& mutex, Entries& entries, const Camera& camera,
                                           std::size_t capacity, Make make) {
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& e : entries) {
      if (SameCamera(e.camera, camera)) return e.table;
    }
  }
  auto table = std::make_shared<const BearingTable>(make(camera));  // outside the lock
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& e : entries) {
    if (SameCamera(e.camera, camera)) return e.table;  // another thread was faster
  }
  if (entries.size() >= capacity) entries.erase(entries.begin());
  entries.push_back({camera, table});
  return table;
}

}  // namespace

BearingTable MakePanoramaBearings(const vision::EquirectCamera& camera) {
  BearingTable t = Allocate(camera.width(), camera.height());
  for (int v = 0; v < t.height; ++v) {
    for (int u = 0; u < t.width; ++u) {
      Set(t, u, v, camera.PixelToBearing({static_cast<double>(u), static_cast<double>(v)}));
    }
  }
  return t;
}

BearingTable MakePinholeBearings(const PinholeCamera& camera) {
  BearingTable t = Allocate(camera.width, camera.height);
  for (int v = 0; v < t.height; ++v) {
    for (int u = 0; u < t.width; ++u) {
      Set(t, u, v, camera.PixelToBearing({static_cast<double>(u), static_cast<double>(v)}));
    }
  }
  return t;
}

const RayCache& SharedRayCache() {
  static const RayCache cache;
  return cache;
}

std::shared_ptr<const BearingTable> RayCache::Panorama(const vision::EquirectCamera& camera) const {
  return Lookup(mutex_, panoramas_, camera, kCapacity, MakePanoramaBearings);
}

std::shared_ptr<const BearingTable> RayCache::Pinhole(const PinholeCamera& camera) const {
  return Lookup(mutex_, pinholes_, camera, kCapacity, MakePinholeBearings);
}

}  // namespace evermap::sim::render
