// What the simulated robot carries and how it moves: one options struct per
// sensor and for the robot, read from ini/sim.ini ([sim_*] sections) with the
// strict reader. Poses of sensors are in the robot body frame (x forward,
// y left, z up, origin on the floor between the wheels).
#pragma once

#include <optional>
#include <string>

#include "evermap/sim/renderer.h"
#include "evermap/vision/equirect_camera.h"

namespace evermap::config {
class IniFile;
class IniSection;
}  // namespace evermap::config

namespace evermap::sim {

struct RobotOptions {
  double radius_m = 0.26;          // collision disk
  double height_m = 1.3;           // obstacles below this height block it
  double max_speed_mps = 0.5;
  double max_turn_rate_rad_s = 1.0;
  double accel_time_constant_s = 0.2;  // first-order velocity response
  double step_s = 0.02;            // simulation step
  static RobotOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// Odometry error as a random walk: the standard deviation of the error
// accumulated over a motion grows with the square root of the distance
// driven and of the angle turned, so it does not depend on the step size.
struct OdometryNoiseOptions {
  double trans_std_per_sqrt_m = 0.02;     // m of translation error per sqrt(m) driven
  double trans_std_per_sqrt_rad = 0.005;  // m of translation error per sqrt(rad) turned
  double rot_std_per_sqrt_m = 0.015;      // rad of heading error per sqrt(m) driven
  double rot_std_per_sqrt_rad = 0.02;     // rad of heading error per sqrt(rad) turned
  std::string label = "ODOMETRY";
  static OdometryNoiseOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

struct PanoramaOptions {
  int width = 1024;
  int height = 320;
  double elevation_min_rad = -0.5235987755982988;  // -30 deg
  double elevation_max_rad = 0.7853981633974483;   // +45 deg
  double mount_height_m = 1.2;
  int jpeg_quality = 90;  // as stored in the rawlog (MRPT serialises colour images as JPEG)
  std::string label = "PANO";
  vision::EquirectCamera Camera() const;
  static PanoramaOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// The RGB-D camera's horizontal field of view unless hfov_deg says otherwise.
inline constexpr double kDefaultRgbdHfovRad = 1.0122909661567112;  // 58 deg

struct RgbdOptions {
  // Keys width, height (pixels) and hfov_deg; the pinhole model follows.
  PinholeCamera camera = PinholeCamera::FromHfov(320, 240, kDefaultRgbdHfovRad);
  double mount_x_m = 0.12;
  double mount_height_m = 1.0;
  double max_range_m = 5.0;
  double depth_noise_per_m2 = 0.0012;  // sigma_z = k z^2 (structured-light sensors)
  bool store_points = true;            // also store the 3D point cloud (sensor frame)
  int points_decimation = 4;           // keep every n-th pixel per axis in the cloud
  std::string label = "RGBD";
  static RgbdOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

// A Pioneer-style ring of 16 sonars (8 front, 8 rear).
struct SonarOptions {
  double max_range_m = 5.0;
  double cone_rad = 0.5235987755982988;  // full aperture, 30 deg
  double noise_std_m = 0.01;
  double noise_std_fraction = 0.01;  // plus this fraction of the range
  double ring_radius_m = 0.2;
  double mount_height_m = 0.25;
  int cone_rays = 5;  // rays across the cone per axis (the shortest echo wins)
  std::string label = "SONAR";
  static SonarOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

struct LaserOptions {
  bool enabled = false;
  int rays = 181;
  double fov_rad = 3.141592653589793;
  double max_range_m = 20.0;
  double noise_std_m = 0.01;
  double mount_x_m = 0.15;
  double mount_height_m = 0.3;
  std::string label = "LASER";
  static LaserOptions FromConfig(const config::IniSection& s);
  std::optional<std::string> Validate() const;
};

struct RigOptions {
  RobotOptions robot;
  OdometryNoiseOptions odometry;
  PanoramaOptions panorama;
  RgbdOptions rgbd;
  SonarOptions sonar;
  LaserOptions laser;
  // Reads every [sim_*] rig section (all optional: defaults above).
  static RigOptions FromIni(const config::IniFile& ini);
};

}  // namespace evermap::sim
