#include "evermap/temporal/range_frames.h"

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <cmath>

#include "evermap/core/options.h"
#include "evermap/io/observation_source.h"

namespace evermap::temporal {
namespace {

Eigen::Isometry3d ToEigen(const mrpt::poses::CPose3D& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(p.yaw(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p.pitch(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p.roll(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.x(), p.y(), p.z());
  return t;
}

Cloud PointsOf(const mrpt::obs::CObservation3DRangeScan& o, int decimation) {
  Cloud out;
  if (o.hasPoints3D && !o.points3D_x.empty()) {
    const size_t n = std::min({o.points3D_x.size(), o.points3D_y.size(), o.points3D_z.size()});
    out.reserve(n);
    for (size_t i = 0; i < n; ++i) out.emplace_back(o.points3D_x[i], o.points3D_y[i], o.points3D_z[i]);
    return out;
  }
  if (!o.hasRangeImage) return out;
  const double fx = o.cameraParams.fx(), fy = o.cameraParams.fy();
  const double cx = o.cameraParams.cx(), cy = o.cameraParams.cy();
  if (!(fx > 0) || !(fy > 0)) return out;
  const int rows = static_cast<int>(o.rangeImage.rows()), cols = static_cast<int>(o.rangeImage.cols());
  for (int v = 0; v < rows; v += decimation) {
    for (int u = 0; u < cols; u += decimation) {
      const uint16_t raw = o.rangeImage(v, u);
      if (raw == 0) continue;
      const double r = raw * static_cast<double>(o.rangeUnits);
      Eigen::Vector3d d(1.0, -(u - cx) / fx, -(v - cy) / fy);
      const Eigen::Vector3d p = o.range_is_depth ? Eigen::Vector3d(d * r) : Eigen::Vector3d(d.normalized() * r);
      out.push_back(p.cast<float>());
    }
  }
  return out;
}

Cloud PointsOf(const mrpt::obs::CObservation2DRangeScan& o) {
  Cloud out;
  const size_t n = o.getScanSize();
  if (n < 2) return out;
  const double step = o.aperture / static_cast<double>(n - 1);
  for (size_t i = 0; i < n; ++i) {
    if (!o.getScanRangeValidity(i)) continue;
    const double a = o.rightToLeft ? -0.5 * o.aperture + step * static_cast<double>(i)
                                   : 0.5 * o.aperture - step * static_cast<double>(i);
    const double r = o.getScanRange(i);
    if (!(r > 0) || r >= o.maxRange) continue;
    out.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), 0.0f);
  }
  return out;
}

}  // namespace

std::optional<std::string> RangeFrameOptions::Validate() const {
  config::Validator v;
  v.Check(range_image_decimation >= 1, "range_image_decimation", range_image_decimation, "must be >= 1");
  return v.Error();
}

std::optional<RangeFrame> RangeFrameOf(const mrpt::obs::CObservation& obs, const std::optional<Pose2D>& odometry,
                                       const RangeFrameOptions& options) {
  RangeFrame f;
  if (const auto* rgbd = dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(&obs)) {
    f.points_sensor = PointsOf(*rgbd, std::max(1, options.range_image_decimation));
  } else if (const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs)) {
    f.points_sensor = PointsOf(*scan);
  } else {
    return std::nullopt;
  }
  mrpt::poses::CPose3D sensor;
  obs.getSensorPose(sensor);
  f.sensor_on_robot = ToEigen(sensor);
  f.stamp = obs.timestamp.time_since_epoch().count();
  f.sensor_label = obs.sensorLabel;
  f.odometry = odometry;
  return f;
}

uint64_t ReadRangeFrames(io::ObservationSource& source, const RangeFrameOptions& options,
                         const std::function<void(const RangeFrame&)>& on_frame) {
  uint64_t frames = 0;
  source.Run([&](const io::SourceItem& item) {
    if (auto f = RangeFrameOf(*item.observation, item.odometry, options)) {
      ++frames;
      on_frame(*f);
    }
  });
  return frames;
}

}  // namespace evermap::temporal
