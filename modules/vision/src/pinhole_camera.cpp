#include "evermap/vision/pinhole_camera.h"

#include <cmath>

#include "evermap/core/options.h"

namespace evermap::vision {

PinholeIntrinsics PinholeIntrinsics::FromHfov(int width, int height, double hfov_rad) {
  PinholeIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Vector3d PinholeIntrinsics::PixelToBearing(const Pixel& p) const {
  return Eigen::Vector3d(1.0, -(p.u - cx) / fx, -(p.v - cy) / fy).normalized();
}

std::optional<Pixel> PinholeIntrinsics::BearingToPixel(const Eigen::Vector3d& b) const {
  if (!(b.x() > 0.0) || !b.allFinite()) return std::nullopt;
  return Pixel{cx - fx * b.y() / b.x(), cy - fy * b.z() / b.x()};
}

std::optional<std::string> PinholeIntrinsics::Validate() const {
  using config::Range;
  return config::Validator()
      .CheckRange("width", width, Range::Closed(1, 100000))
      .CheckRange("height", height, Range::Closed(1, 100000))
      .CheckRange("fx", fx, Range::Positive())
      .CheckRange("fy", fy, Range::Positive())
      .CheckRange("cx", cx, Range::Any())
      .CheckRange("cy", cy, Range::Any())
      .Error();
}

}  // namespace evermap::vision
