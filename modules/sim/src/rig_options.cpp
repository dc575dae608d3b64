#include "evermap/sim/rig_options.h"

#include <cmath>
#include <numbers>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::sim {

using config::Range;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

RobotOptions RobotOptions::FromConfig(const config::IniSection& s) {
  RobotOptions o;
  o.radius_m = s.GetDouble("radius_m", o.radius_m, Range::OpenClosed(0, 2));
  o.height_m = s.GetDouble("height_m", o.height_m, Range::OpenClosed(0, 3));
  o.max_speed_mps = s.GetDouble("max_speed_mps", o.max_speed_mps, Range::OpenClosed(0, 5));
  // deg/s: not an angle key (those end in _deg), so converted here.
  o.max_turn_rate_rad_s = kDeg * s.GetDouble("max_turn_rate_deg_s", o.max_turn_rate_rad_s / kDeg, Range::OpenClosed(0, 720));
  o.accel_time_constant_s =
      s.GetDouble("accel_time_constant_s", o.accel_time_constant_s, Range::Closed(0, 10));
  o.step_s = s.GetDouble("step_s", o.step_s, Range::Closed(0.001, 0.5));
  return o;
}

std::optional<std::string> RobotOptions::Validate() const {
  return config::Validator()
      .CheckRange("radius_m", radius_m, Range::OpenClosed(0, 2))
      .CheckRange("height_m", height_m, Range::OpenClosed(0, 3))
      .CheckRange("max_speed_mps", max_speed_mps, Range::OpenClosed(0, 5))
      .CheckRange("max_turn_rate_rad_s", max_turn_rate_rad_s, Range::OpenClosed(0, 4 * std::numbers::pi))
      .CheckRange("accel_time_constant_s", accel_time_constant_s, Range::Closed(0, 10))
      .CheckRange("step_s", step_s, Range::Closed(0.001, 0.5))
      .Error();
}

OdometryNoiseOptions OdometryNoiseOptions::FromConfig(const config::IniSection& s) {
  OdometryNoiseOptions o;
  o.trans_std_per_sqrt_m = s.GetDouble("trans_std_per_sqrt_m", o.trans_std_per_sqrt_m, Range::Closed(0, 1));
  o.trans_std_per_sqrt_rad =
      s.GetDouble("trans_std_per_sqrt_rad", o.trans_std_per_sqrt_rad, Range::Closed(0, 1));
  o.rot_std_per_sqrt_m =
      kDeg * s.GetDouble("rot_std_deg_per_sqrt_m", o.rot_std_per_sqrt_m / kDeg, Range::Closed(0, 45));
  o.rot_std_per_sqrt_rad =
      kDeg * s.GetDouble("rot_std_deg_per_sqrt_rad", o.rot_std_per_sqrt_rad / kDeg, Range::Closed(0, 45));
  o.label = s.GetString("label", o.label);
  return o;
}

std::optional<std::string> OdometryNoiseOptions::Validate() const {
  return config::Validator()
      .CheckRange("trans_std_per_sqrt_m", trans_std_per_sqrt_m, Range::Closed(0, 1))
      .CheckRange("trans_std_per_sqrt_rad", trans_std_per_sqrt_rad, Range::Closed(0, 1))
      .CheckRange("rot_std_per_sqrt_m", rot_std_per_sqrt_m, Range::Closed(0, 45 * kDeg))
      .CheckRange("rot_std_per_sqrt_rad", rot_std_per_sqrt_rad, Range::Closed(0, 45 * kDeg))
      .Check(!label.empty(), "label", label, "must not be empty")
      .Error();
}

vision::EquirectCamera PanoramaOptions::Camera() const {
  return vision::EquirectCamera(width, height, elevation_min_rad, elevation_max_rad);
}

PanoramaOptions PanoramaOptions::FromConfig(const config::IniSection& s) {
  PanoramaOptions o;
  o.width = static_cast<int>(s.GetInt("width", o.width, Range::Closed(16, 16384)));
  o.height = static_cast<int>(s.GetInt("height", o.height, Range::Closed(8, 8192)));
  o.elevation_min_rad = s.GetAngleDeg("elevation_min_deg", -30.0, Range::Closed(-90, 90));
  o.elevation_max_rad = s.GetAngleDeg("elevation_max_deg", 45.0, Range::Closed(-90, 90));
  o.mount_height_m = s.GetDouble("mount_height_m", o.mount_height_m, Range::Closed(0.05, 2.5));
  o.jpeg_quality = static_cast<int>(s.GetInt("jpeg_quality", o.jpeg_quality, Range::Closed(1, 100)));
  o.label = s.GetString("label", o.label);
  return o;
}

std::optional<std::string> PanoramaOptions::Validate() const {
  return config::Validator()
      .CheckRange("width", width, Range::Closed(16, 16384))
      .CheckRange("height", height, Range::Closed(8, 8192))
      .Check(elevation_min_rad < elevation_max_rad, "elevation_min_rad", elevation_min_rad,
             "must be < elevation_max_rad")
      .CheckRange("mount_height_m", mount_height_m, Range::Closed(0.05, 2.5))
      .CheckRange("jpeg_quality", jpeg_quality, Range::Closed(1, 100))
      .Check(!label.empty(), "label", label, "must not be empty")
      .Error();
}

PinholeCamera PinholeFromHfov(int width, int height, double hfov_rad) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

RgbdOptions RgbdOptions::FromConfig(const config::IniSection& s) {
  RgbdOptions o;
  const int width = static_cast<int>(s.GetInt("width", o.camera.width, Range::Closed(8, 4096)));
  const int height = static_cast<int>(s.GetInt("height", o.camera.height, Range::Closed(8, 4096)));
  const double hfov = s.GetAngleDeg("hfov_deg", 58.0, Range::Open(1, 170));
  o.camera = PinholeFromHfov(width, height, hfov);
  o.mount_x_m = s.GetDouble("mount_x_m", o.mount_x_m, Range::Closed(-1, 1));
  o.mount_height_m = s.GetDouble("mount_height_m", o.mount_height_m, Range::Closed(0.05, 2.5));
  o.max_range_m = s.GetDouble("max_range_m", o.max_range_m, Range::OpenClosed(0, 60));
  o.depth_noise_per_m2 = s.GetDouble("depth_noise_per_m2", o.depth_noise_per_m2, Range::Closed(0, 0.1));
  o.store_points = s.GetBool("store_points", o.store_points);
  o.points_decimation =
      static_cast<int>(s.GetInt("points_decimation", o.points_decimation, Range::Closed(1, 64)));
  o.label = s.GetString("label", o.label);
  return o;
}

std::optional<std::string> RgbdOptions::Validate() const {
  return config::Validator()
      .CheckRange("width", camera.width, Range::Closed(8, 4096))
      .CheckRange("height", camera.height, Range::Closed(8, 4096))
      .CheckRange("fx", camera.fx, Range::Positive())
      .CheckRange("fy", camera.fy, Range::Positive())
      .CheckRange("max_range_m", max_range_m, Range::OpenClosed(0, 60))
      .CheckRange("depth_noise_per_m2", depth_noise_per_m2, Range::Closed(0, 0.1))
      .CheckRange("points_decimation", points_decimation, Range::Closed(1, 64))
      .Check(!label.empty(), "label", label, "must not be empty")
      .Error();
}

SonarOptions SonarOptions::FromConfig(const config::IniSection& s) {
  SonarOptions o;
  o.max_range_m = s.GetDouble("max_range_m", o.max_range_m, Range::OpenClosed(0, 20));
  o.cone_rad = s.GetAngleDeg("cone_deg", 30.0, Range::Closed(0, 90));
  o.noise_std_m = s.GetDouble("noise_std_m", o.noise_std_m, Range::Closed(0, 1));
  o.noise_std_fraction = s.GetDouble("noise_std_fraction", o.noise_std_fraction, Range::Closed(0, 0.5));
  o.ring_radius_m = s.GetDouble("ring_radius_m", o.ring_radius_m, Range::Closed(0, 1));
  o.mount_height_m = s.GetDouble("mount_height_m", o.mount_height_m, Range::Closed(0.01, 2.5));
  o.cone_rays = static_cast<int>(s.GetInt("cone_rays", o.cone_rays, Range::Closed(1, 15)));
  o.label = s.GetString("label", o.label);
  return o;
}

std::optional<std::string> SonarOptions::Validate() const {
  return config::Validator()
      .CheckRange("max_range_m", max_range_m, Range::OpenClosed(0, 20))
      .CheckRange("cone_rad", cone_rad, Range::Closed(0, std::numbers::pi / 2))
      .CheckRange("noise_std_m", noise_std_m, Range::Closed(0, 1))
      .CheckRange("cone_rays", cone_rays, Range::Closed(1, 15))
      .Check(!label.empty(), "label", label, "must not be empty")
      .Error();
}

LaserOptions LaserOptions::FromConfig(const config::IniSection& s) {
  LaserOptions o;
  o.enabled = s.GetBool("enabled", o.enabled);
  o.rays = static_cast<int>(s.GetInt("rays", o.rays, Range::Closed(2, 10000)));
  o.fov_rad = s.GetAngleDeg("fov_deg", 180.0, Range::OpenClosed(0, 360));
  o.max_range_m = s.GetDouble("max_range_m", o.max_range_m, Range::OpenClosed(0, 200));
  o.noise_std_m = s.GetDouble("noise_std_m", o.noise_std_m, Range::Closed(0, 1));
  o.mount_x_m = s.GetDouble("mount_x_m", o.mount_x_m, Range::Closed(-1, 1));
  o.mount_height_m = s.GetDouble("mount_height_m", o.mount_height_m, Range::Closed(0.01, 2.5));
  o.label = s.GetString("label", o.label);
  return o;
}

std::optional<std::string> LaserOptions::Validate() const {
  return config::Validator()
      .CheckRange("rays", rays, Range::Closed(2, 10000))
      .CheckRange("fov_rad", fov_rad, Range::OpenClosed(0, 2 * std::numbers::pi))
      .CheckRange("max_range_m", max_range_m, Range::OpenClosed(0, 200))
      .Check(!label.empty(), "label", label, "must not be empty")
      .Error();
}

RigOptions RigOptions::FromIni(const config::IniFile& ini) {
  RigOptions o;
  auto load = [&ini]<class T>(const char* name, T& out) {
    if (auto s = ini.OptionalSection(name)) out = config::LoadOptions<T>(*s);
  };
  load("sim_robot", o.robot);
  load("sim_odometry", o.odometry);
  load("sim_panorama", o.panorama);
  load("sim_rgbd", o.rgbd);
  load("sim_sonar", o.sonar);
  load("sim_laser", o.laser);
  return o;
}

}  // namespace evermap::sim
