// The Embree side of the renderer: one device and one static BVH over the
// boxes of a Scene, and packet intersection against it.
//
// Every Box becomes 6 quads (one per face) of a single quad geometry, so a
// hit's primID maps back as box = primID / 6, face = primID % 6 (FaceIndex
// order, see box_geometry.h). One process-wide device (created on first
// use) runs with threads=1 so every build is
// deterministic and never oversubscribes the machine; the scene is built
// with RTC_BUILD_QUALITY_MEDIUM (see embree_scene.cpp for why not HIGH).
//
// Failure: any Embree error during construction throws evermap::Error with
// Embree's error code and message. After construction the object is
// immutable and Intersect16() may be called from several threads.
#pragma once

#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>

#include "evermap/sim/scene.h"

namespace evermap::sim::render {

// Marker for "no hit" in PacketHits::prim.
inline constexpr std::uint32_t kNoPrim = RTC_INVALID_GEOMETRY_ID;

class EmbreeScene {
 public:
  explicit EmbreeScene(const std::vector<Box>& boxes);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Intersects the valid rays of `packet` (valid[i] = -1 valid, 0 not);
  // fills packet.hit.primID (kNoPrim if no hit, also for invalid lanes) and
  // packet.ray.tfar. `coherent` selects Embree's coherent-ray traversal
  // (camera rays).
  void Intersect16(const int* valid, RTCRayHit16& packet, bool coherent) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace evermap::sim::render
