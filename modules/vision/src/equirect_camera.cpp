#include "evermap/vision/equirect_camera.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "evermap/vision/angles.h"

namespace evermap::vision {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

EquirectCamera EquirectCamera::FullSphere(int width, int height) {
  return EquirectCamera(width, height, -kPi / 2, kPi / 2);
}

EquirectCamera EquirectCamera::SquarePixels(int width, int height) {
  assert(width > 0 && height > 0 && height <= width / 2);
  const double half = kPi * height / width;
  return EquirectCamera(width, height, -half, half);
}

EquirectCamera::EquirectCamera(int width, int height, double elevation_min_rad,
                               double elevation_max_rad)
    : width_(width),
      height_(height),
      elevation_min_rad_(elevation_min_rad),
      elevation_max_rad_(elevation_max_rad) {
  assert(width > 0 && height > 0);
  assert(-kPi / 2 <= elevation_min_rad && elevation_min_rad < elevation_max_rad &&
         elevation_max_rad <= kPi / 2);
}

double EquirectCamera::Azimuth(double u) const {
  return WrapToPi(kPi - kTwoPi * (u + 0.5) / width_);
}

double EquirectCamera::Elevation(double v) const {
  return elevation_max_rad_ - (elevation_max_rad_ - elevation_min_rad_) * (v + 0.5) / height_;
}

double EquirectCamera::Column(double azimuth_rad) const {
  // (pi - phi) / 2pi in [0, 1) for phi in (-pi, pi]; wrap first so any phi works.
  double t = (kPi - WrapToPi(azimuth_rad)) / kTwoPi;  // in (0, 1]
  if (t >= 1.0) t -= 1.0;                            // phi = -pi is the same seam as +pi
  const double u = t * width_ - 0.5;
  return u < width_ - 0.5 ? u : -0.5;
}

double EquirectCamera::Row(double elevation_rad) const {
  return (elevation_max_rad_ - elevation_rad) * height_ /
             (elevation_max_rad_ - elevation_min_rad_) -
         0.5;
}

Eigen::Vector3d EquirectCamera::PixelToBearing(const Pixel& p) const {
  const double phi = kPi - kTwoPi * (p.u + 0.5) / width_;
  const double theta = Elevation(p.v);
  const double c = std::cos(theta);
  return {c * std::cos(phi), c * std::sin(phi), std::sin(theta)};
}

std::optional<Pixel> EquirectCamera::BearingToPixel(const Eigen::Vector3d& bearing) const {
  const double horizontal = std::hypot(bearing.x(), bearing.y());
  if (horizontal == 0.0 && bearing.z() == 0.0) return std::nullopt;
  const double theta = std::atan2(bearing.z(), horizontal);
  // A tiny tolerance so that the band's own edges (and round-off at them) map.
  constexpr double kEps = 1e-12;
  if (theta < elevation_min_rad_ - kEps || theta > elevation_max_rad_ + kEps) return std::nullopt;
  const double phi = std::atan2(bearing.y(), bearing.x());  // (-pi, pi]; 0 at the poles
  Pixel p;
  p.u = Column(phi);
  p.v = std::clamp(Row(theta), -0.5, height_ - 0.5);
  return p;
}

double EquirectCamera::ColumnsPerRadian() const { return width_ / kTwoPi; }

}  // namespace evermap::vision
