// The pinhole camera model of a perspective image (the RGB image of an RGB-D
// camera, the default camera of the spectral feature places): pixel ↔
// bearing with the intrinsics fx, fy, cx, cy, no distortion.
//
// Convention (architecture.md frames, as the equirectangular model): the
// camera frame is x forward (the optical axis), y left, z up; pixel u grows
// to the right and v downwards, integer (u, v) are pixel centres. So
//   bearing(u, v) = normalise(1, −(u − cx)/fx, −(v − cy)/fy)
//   pixel(b)      = (cx − fx·b.y/b.x, cy − fy·b.z/b.x)   for b.x > 0.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "evermap/vision/equirect_camera.h"

namespace evermap::vision {

struct PinholeIntrinsics {
  int width = 320;
  int height = 240;
  double fx = 285.0;
  double fy = 285.0;
  double cx = 159.5;
  double cy = 119.5;

  // Square pixels, principal point at the image centre, horizontal field of
  // view `hfov_rad` (the simulator's RGB-D model).
  static PinholeIntrinsics FromHfov(int width, int height, double hfov_rad);

  // Unit bearing of a pixel (any pixel, also outside the image).
  Eigen::Vector3d PixelToBearing(const Pixel& p) const;
  // Pixel of a bearing; nullopt unless it points in front of the camera
  // (b.x > 0). The pixel may lie outside the image.
  std::optional<Pixel> BearingToPixel(const Eigen::Vector3d& bearing) const;
  bool InImage(const Pixel& p) const {
    return p.u >= -0.5 && p.u < width - 0.5 && p.v >= -0.5 && p.v < height - 0.5;
  }

  // Message naming the first violated rule (sizes > 0, focal lengths > 0 and
  // finite, finite principal point), or nullopt.
  std::optional<std::string> Validate() const;
  friend bool operator==(const PinholeIntrinsics&, const PinholeIntrinsics&) = default;
};

}  // namespace evermap::vision
