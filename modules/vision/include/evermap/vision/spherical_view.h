// SphericalView: what evermap keeps of one panorama - its features as unit
// bearing vectors (camera frame, x forward, y left, z up) with descriptors
// and keypoint data. Everything downstream (matching, yaw, relative rotation,
// the map's node table) works on views, never on images.
//
// Invariant: keypoints(), bearings() and descriptors().rows() have the same
// length; bearing i is camera().PixelToBearing(keypoints()[i].pixel).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evermap/core/byte_io.h"
#include "evermap/vision/descriptors.h"
#include "evermap/vision/detector_kind.h"
#include "evermap/vision/equirect_camera.h"

namespace evermap::vision {

struct ViewKeypoint {
  Pixel pixel;            // equirectangular pixel coordinates (see equirect_camera.h)
  float response = 0.0f;  // detector response (larger = stronger)
  float size_px = 0.0f;   // diameter of the described patch, in level-0 pixels
  int32_t octave = 0;     // pyramid level the keypoint was detected on
  friend bool operator==(const ViewKeypoint&, const ViewKeypoint&) = default;
};

class SphericalView {
 public:
  // An empty view (no features) of a 1 x 1 full-sphere camera.
  SphericalView();
  // Computes the bearings from the keypoints. Precondition (asserted):
  // keypoints.size() == descriptors.rows().
  SphericalView(EquirectCamera camera, DetectorKind detector, std::vector<ViewKeypoint> keypoints,
                DescriptorMatrix descriptors);

  const EquirectCamera& camera() const { return camera_; }
  DetectorKind detector() const { return detector_; }
  size_t size() const { return keypoints_.size(); }
  bool empty() const { return keypoints_.empty(); }
  const std::vector<ViewKeypoint>& keypoints() const { return keypoints_; }
  const std::vector<Eigen::Vector3d>& bearings() const { return bearings_; }
  const DescriptorMatrix& descriptors() const { return descriptors_; }
  // Azimuth of feature i in radians, [-pi, pi) (atan2 of its bearing).
  double Azimuth(size_t i) const;

  friend bool operator==(const SphericalView& a, const SphericalView& b) {
    return a.camera_ == b.camera_ && a.detector_ == b.detector_ && a.keypoints_ == b.keypoints_ &&
           a.descriptors_ == b.descriptors_;
  }

 private:
  EquirectCamera camera_;
  DetectorKind detector_;
  std::vector<ViewKeypoint> keypoints_;
  std::vector<Eigen::Vector3d> bearings_;
  DescriptorMatrix descriptors_;
};

// --- Persistence -----------------------------------------------------------
// Payload encoding (version kViewFormatVersion), for embedding a view as one
// chunk of any evermap container (e.g. a map bundle's node table):
//   u32 camera width, u32 height, f64 elevation min, f64 max (radians)
//   u8 detector kind, u8 descriptor kind, u32 descriptor dims
//   VarU64 n, then n keypoints (f64 u, f64 v, f32 response, f32 size, i32 octave)
//   descriptor rows: n * dims bytes (binary) or n * dims f32 (float)
// Bearings are not stored: they are recomputed from the pixels on load.
inline constexpr uint32_t kViewFormatVersion = 1;

void EncodeView(const SphericalView& view, ByteWriter& out);
// Decodes one view; DataError (naming the reader's context and byte) on
// truncation or invalid fields (unknown kinds, bad camera, pixels outside the
// image, non-finite values). Does not require the reader to be at its end.
SphericalView DecodeView(ByteReader& in);

// A stand-alone view file: an evermap container of kind "EVSV" holding one
// "VIEW" chunk. WriteViewFile is atomic; ReadViewFile throws IoError or
// DataError naming the path.
std::vector<uint8_t> SerializeViewFile(const SphericalView& view);
SphericalView ParseViewFile(std::span<const uint8_t> bytes, const std::string& source_name);
void WriteViewFile(const SphericalView& view, const std::string& path);
SphericalView ReadViewFile(const std::string& path);

}  // namespace evermap::vision
