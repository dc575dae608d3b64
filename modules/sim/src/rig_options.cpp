#include "evermap/sim/rig_options.h"

#include <cmath>
#include <numbers>

#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"

namespace evermap::sim {

using config::Range;

namespace {

using config::Angle;
using config::Flag;
using config::Integer;
using config::Number;
using config::OptionTable;
using config::Scaled;
using config::Text;

// deg/s and deg/sqrt(x) keys: not angle keys (those end in _deg), so scaled.
constexpr double kDeg = std::numbers::pi / 180.0;

config::Validator& CheckLabel(config::Validator& v, const std::string& label) {
  return v.Check(!label.empty(), "label", label, "must not be empty");
}

const OptionTable<RobotOptions>& RobotTable() {
  using O = RobotOptions;
  static const OptionTable<O> table = {
      Number("radius_m", &O::radius_m, Range::OpenClosed(0, 2)),
      Number("height_m", &O::height_m, Range::OpenClosed(0, 3)),
      Number("max_speed_mps", &O::max_speed_mps, Range::OpenClosed(0, 5)),
      Scaled("max_turn_rate_deg_s", "max_turn_rate_rad_s", &O::max_turn_rate_rad_s,
             Range::OpenClosed(0, 720), kDeg),
      Number("accel_time_constant_s", &O::accel_time_constant_s, Range::Closed(0, 10)),
      Number("step_s", &O::step_s, Range::Closed(0.001, 0.5)),
  };
  return table;
}

const OptionTable<OdometryNoiseOptions>& OdometryNoiseTable() {
  using O = OdometryNoiseOptions;
  static const OptionTable<O> table = {
      Number("trans_std_per_sqrt_m", &O::trans_std_per_sqrt_m, Range::Closed(0, 1)),
      Number("trans_std_per_sqrt_rad", &O::trans_std_per_sqrt_rad, Range::Closed(0, 1)),
      Scaled("rot_std_deg_per_sqrt_m", "rot_std_per_sqrt_m", &O::rot_std_per_sqrt_m,
             Range::Closed(0, 45), kDeg),
      Scaled("rot_std_deg_per_sqrt_rad", "rot_std_per_sqrt_rad", &O::rot_std_per_sqrt_rad,
             Range::Closed(0, 45), kDeg),
      Text("label", &O::label),
  };
  return table;
}

const OptionTable<PanoramaOptions>& PanoramaTable() {
  using O = PanoramaOptions;
  static const OptionTable<O> table = {
      Integer("width", &O::width, Range::Closed(16, 16384)),
      Integer("height", &O::height, Range::Closed(8, 8192)),
      Angle("elevation_min_deg", &O::elevation_min_rad, Range::Closed(-90, 90)),
      Angle("elevation_max_deg", &O::elevation_max_rad, Range::Closed(-90, 90)),
      Number("mount_height_m", &O::mount_height_m, Range::Closed(0.05, 2.5)),
      Integer("jpeg_quality", &O::jpeg_quality, Range::Closed(1, 100)),
      Text("label", &O::label),
  };
  return table;
}

// The RGB-D camera spans three keys, so it is one Custom entry.
const Range kRgbdPixels = Range::Closed(8, 4096);

void ReadRgbdCamera(const config::IniSection& s, RgbdOptions& o) {
  const int width = static_cast<int>(s.GetInt("width", o.camera.width, kRgbdPixels));
  const int height = static_cast<int>(s.GetInt("height", o.camera.height, kRgbdPixels));
  const double hfov = s.Has("hfov_deg") ? s.GetAngleDeg("hfov_deg", Range::Open(1, 170))
                                        : kDefaultRgbdHfovRad;
  o.camera = PinholeCamera::FromHfov(width, height, hfov);
}

void CheckRgbdCamera(const RgbdOptions& o, config::Validator& v) {
  v.CheckRange("width", o.camera.width, kRgbdPixels)
      .CheckRange("height", o.camera.height, kRgbdPixels)
      .CheckRange("fx", o.camera.fx, Range::Positive())
      .CheckRange("fy", o.camera.fy, Range::Positive());
}

const OptionTable<RgbdOptions>& RgbdTable() {
  using O = RgbdOptions;
  static const OptionTable<O> table = {
      config::Custom<O>("width, height, hfov_deg", ReadRgbdCamera, CheckRgbdCamera),
      Number("mount_x_m", &O::mount_x_m, Range::Closed(-1, 1)),
      Number("mount_height_m", &O::mount_height_m, Range::Closed(0.05, 2.5)),
      Number("max_range_m", &O::max_range_m, Range::OpenClosed(0, 60)),
      Number("depth_noise_per_m2", &O::depth_noise_per_m2, Range::Closed(0, 0.1)),
      Flag("store_points", &O::store_points),
      Integer("points_decimation", &O::points_decimation, Range::Closed(1, 64)),
      Text("label", &O::label),
  };
  return table;
}

const OptionTable<SonarOptions>& SonarTable() {
  using O = SonarOptions;
  static const OptionTable<O> table = {
      Number("max_range_m", &O::max_range_m, Range::OpenClosed(0, 20)),
      Angle("cone_deg", &O::cone_rad, Range::Closed(0, 90)),
      Number("noise_std_m", &O::noise_std_m, Range::Closed(0, 1)),
      Number("noise_std_fraction", &O::noise_std_fraction, Range::Closed(0, 0.5)),
      Number("ring_radius_m", &O::ring_radius_m, Range::Closed(0, 1)),
      Number("mount_height_m", &O::mount_height_m, Range::Closed(0.01, 2.5)),
      Integer("cone_rays", &O::cone_rays, Range::Closed(1, 15)),
      Text("label", &O::label),
  };
  return table;
}

const OptionTable<LaserOptions>& LaserTable() {
  using O = LaserOptions;
  static const OptionTable<O> table = {
      Flag("enabled", &O::enabled),
      Integer("rays", &O::rays, Range::Closed(2, 10000)),
      Angle("fov_deg", &O::fov_rad, Range::OpenClosed(0, 360)),
      Number("max_range_m", &O::max_range_m, Range::OpenClosed(0, 200)),
      Number("noise_std_m", &O::noise_std_m, Range::Closed(0, 1)),
      Number("mount_x_m", &O::mount_x_m, Range::Closed(-1, 1)),
      Number("mount_height_m", &O::mount_height_m, Range::Closed(0.01, 2.5)),
      Text("label", &O::label),
  };
  return table;
}

}  // namespace

RobotOptions RobotOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, RobotTable());
}

std::optional<std::string> RobotOptions::Validate() const {
  return config::ValidateOptions(*this, RobotTable()).Error();
}

OdometryNoiseOptions OdometryNoiseOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, OdometryNoiseTable());
}

std::optional<std::string> OdometryNoiseOptions::Validate() const {
  auto v = config::ValidateOptions(*this, OdometryNoiseTable());
  return CheckLabel(v, label).Error();
}

vision::EquirectCamera PanoramaOptions::Camera() const {
  return vision::EquirectCamera(width, height, elevation_min_rad, elevation_max_rad);
}

PanoramaOptions PanoramaOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, PanoramaTable());
}

std::optional<std::string> PanoramaOptions::Validate() const {
  auto v = config::ValidateOptions(*this, PanoramaTable());
  v.Check(elevation_min_rad < elevation_max_rad, "elevation_min_rad", elevation_min_rad,
          "must be < elevation_max_rad");
  return CheckLabel(v, label).Error();
}

RgbdOptions RgbdOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, RgbdTable());
}

std::optional<std::string> RgbdOptions::Validate() const {
  auto v = config::ValidateOptions(*this, RgbdTable());
  return CheckLabel(v, label).Error();
}

SonarOptions SonarOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, SonarTable());
}

std::optional<std::string> SonarOptions::Validate() const {
  auto v = config::ValidateOptions(*this, SonarTable());
  return CheckLabel(v, label).Error();
}

LaserOptions LaserOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, LaserTable());
}

std::optional<std::string> LaserOptions::Validate() const {
  auto v = config::ValidateOptions(*this, LaserTable());
  return CheckLabel(v, label).Error();
}

RigOptions RigOptions::FromIni(const config::IniFile& ini) {
  RigOptions o;
  config::OptionsFile(ini)
      .Read("sim_robot", o.robot)
      .Read("sim_odometry", o.odometry)
      .Read("sim_panorama", o.panorama)
      .Read("sim_rgbd", o.rgbd)
      .Read("sim_sonar", o.sonar)
      .Read("sim_laser", o.laser);
  return o;
}

}  // namespace evermap::sim
