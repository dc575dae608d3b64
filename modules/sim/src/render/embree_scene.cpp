#include "render/embree_scene.h"

#include <string>

#include "evermap/core/error.h"
#include "render/box_geometry.h"

namespace evermap::sim::render {
namespace {

const char* ErrorName(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "?";
}

// Throws if Embree recorded an error on `device` (or could not create it).
void Check(RTCDevice device, const char* step) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) {
    throw Error(std::string("sim renderer: Embree failed to ") + step + ": " + ErrorName(e));
  }
}

// The process-wide device (creating one costs tens of milliseconds, and
// worlds create a Renderer per scene). Created on first use, thread-safe;
// it holds one reference for the process lifetime, each scene another.
RTCDevice SharedDevice() {
  static const RTCDevice device = rtcNewDevice("threads=1");
  if (device == nullptr) {
    throw Error(std::string("sim renderer: Embree could not create a device: ") +
                ErrorName(rtcGetDeviceError(nullptr)));
  }
  return device;
}

}  // namespace

EmbreeScene::EmbreeScene(const std::vector<Box>& boxes) {
  device_ = SharedDevice();
  rtcRetainDevice(device_);
  try {
    scene_ = rtcNewScene(device_);
    Check(device_, "create a scene");
    // MEDIUM, not HIGH: HIGH adds spatial splits, which pay off for long
    // thin triangles but not for boxes. Measured on the office (20 camera
    // poses along the route, frames of both builds interleaved): RGB-D and
    // panorama frames ~15 % faster, and the BVH builds in 2.9 ms, not 6.6.
    constexpr RTCBuildQuality kQuality = RTC_BUILD_QUALITY_MEDIUM;
    rtcSetSceneBuildQuality(scene_, kQuality);
    // No RTC_SCENE_FLAG_ROBUST: it costs ~20 % of the traversal time and is
    // not needed for determinism; closed rooms show no holes at shared edges
    // (test ClosedRoomHasNoHolesAtEdges).
    if (!boxes.empty()) {
      RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_QUAD);
      Check(device_, "create the box geometry");
      rtcSetGeometryBuildQuality(geom, kQuality);
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8 * boxes.size()));
      auto* quads = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), 6 * boxes.size()));
      Check(device_, "allocate the box buffers");
      if (vertices == nullptr || quads == nullptr) {
        rtcReleaseGeometry(geom);
        throw Error("sim renderer: Embree returned no geometry buffer");
      }
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        const auto corners = BoxCorners(boxes[b]);
        for (std::size_t i = 0; i < 8; ++i) {
          for (int k = 0; k < 3; ++k) vertices[3 * (8 * b + i) + k] = static_cast<float>(corners[i][k]);
        }
        for (std::size_t f = 0; f < 6; ++f) {
          for (std::size_t k = 0; k < 4; ++k) {
            quads[4 * (6 * b + f) + k] = static_cast<unsigned>(8 * b) + static_cast<unsigned>(kFaceCorners[f][k]);
          }
        }
      }
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
      Check(device_, "commit the box geometry");
    }
    rtcCommitScene(scene_);
    Check(device_, "build the BVH");
  } catch (...) {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

void EmbreeScene::Intersect16(const int* valid, RTCRayHit16& packet, bool coherent) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  for (int i = 0; i < 16; ++i) {
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.primID[i] = kNoPrim;
  }
  rtcIntersect16(valid, scene_, &context, &packet);
  for (int i = 0; i < 16; ++i) {
    if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) packet.hit.primID[i] = kNoPrim;
  }
}

}  // namespace evermap::sim::render
