// The equirectangular panoramic camera model: the one place where pixels and
// bearing vectors are converted (architecture.md, "Equirectangular images").
//
// Convention (MRPT/ROS frame: x forward, y left, z up):
//   - the image width W spans 360 deg of azimuth; the centre of column u
//     (u = 0 .. W-1, OpenCV-style: integer u is the pixel centre) has
//         phi(u) = pi - 2 pi (u + 0.5) / W
//     so the image centre looks forward (phi = 0) and phi grows to the LEFT;
//     the left image edge (u = -0.5) and the right edge (u = W - 0.5) are both
//     the seam at phi = +-pi (straight back);
//   - rows span elevation [theta_max, theta_min] top to bottom, linearly:
//         theta(v) = theta_max - (theta_max - theta_min) (v + 0.5) / H
//     so the top edge (v = -0.5) is theta_max and the bottom edge
//     (v = H - 0.5) is theta_min;
//   - bearing b = (cos theta cos phi, cos theta sin phi, sin theta), unit length.
//
// Consequence for rotations: when the camera yaws by +psi (counter-clockwise,
// to the left), every scene point's azimuth decreases by psi, i.e. the scene
// moves to the RIGHT in the image by W psi / (2 pi) columns. A panorama
// circularly shifted right by dx columns is therefore the view after a yaw of
// +2 pi dx / W.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace evermap::config {
class IniSection;
}

namespace evermap::vision {

// Continuous pixel coordinates (u = column, v = row; integers are pixel centres).
struct Pixel {
  double u = 0.0;
  double v = 0.0;
  friend bool operator==(const Pixel&, const Pixel&) = default;
};

class EquirectCamera {
 public:
  // Full sphere: elevation [-90, 90] deg over the image height.
  static EquirectCamera FullSphere(int width, int height);
  // Square pixels (360/W deg each), elevation band symmetric about the
  // horizon: a 1024 x 320 image covers [-56.25, 56.25] deg.
  static EquirectCamera SquarePixels(int width, int height);
  // Explicit elevation band [elevation_min_rad, elevation_max_rad].
  // Preconditions (asserted): width, height > 0 and
  // -pi/2 <= elevation_min_rad < elevation_max_rad <= pi/2.
  EquirectCamera(int width, int height, double elevation_min_rad, double elevation_max_rad);
  // The camera model of a panorama source, from its INI section. Keys:
  // width, height (required, pixels); elevation_min_deg, elevation_max_deg
  // (optional together; default: the SquarePixels band, which needs
  // height <= width / 2). ConfigError naming file, section and key otherwise.
  static EquirectCamera FromConfig(const config::IniSection& section);

  int width() const { return width_; }
  int height() const { return height_; }
  double elevation_min_rad() const { return elevation_min_rad_; }
  double elevation_max_rad() const { return elevation_max_rad_; }

  // Azimuth phi of column coordinate u, wrapped into [-pi, pi).
  double Azimuth(double u) const;
  // Elevation theta of row coordinate v (not clamped: rows outside the image
  // give elevations outside the band).
  double Elevation(double v) const;
  // Column coordinate of azimuth phi, in [-0.5, W - 0.5) (any phi accepted).
  double Column(double azimuth_rad) const;
  // Row coordinate of elevation theta (not clamped).
  double Row(double elevation_rad) const;

  // Unit bearing of a pixel (any u: azimuth wraps; v as in Elevation()).
  Eigen::Vector3d PixelToBearing(const Pixel& p) const;
  // Pixel of a bearing (need not be unit length). nullopt for the zero
  // vector and for bearings whose elevation lies outside the image's band.
  // u is in [-0.5, W - 0.5); v in [-0.5, H - 0.5].
  std::optional<Pixel> BearingToPixel(const Eigen::Vector3d& bearing) const;

  // Columns per radian of azimuth (W / 2 pi).
  double ColumnsPerRadian() const;

  friend bool operator==(const EquirectCamera&, const EquirectCamera&) = default;

 private:
  int width_;
  int height_;
  double elevation_min_rad_;
  double elevation_max_rad_;
};

}  // namespace evermap::vision
