#include "evermap/temporal/rawlog_frames.h"

#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_reader.h"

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

bool IsGroundTruth(const std::string& label) { return label.rfind("GROUND_TRUTH", 0) == 0; }

}  // namespace

std::optional<RangeFrame> ObservationAdapter::Add(const mrpt::obs::CObservation& obs) {
  if (IsGroundTruth(obs.sensorLabel)) return std::nullopt;
  if (const auto* odo = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&obs)) {
    odometry_ = Pose2D{odo->odometry.x(), odo->odometry.y(), odo->odometry.phi()};
    return std::nullopt;
  }
  RangeFrame f;
  if (const auto* rgbd = dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(&obs)) {
    f.points_sensor = PointsOf(*rgbd, options_.range_image_decimation);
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
  f.odometry = odometry_;
  return f;
}

void ObservationAdapter::AddAction(const mrpt::obs::CAction& action) {
  const auto* mov = dynamic_cast<const mrpt::obs::CActionRobotMovement2D*>(&action);
  if (mov == nullptr) return;
  const mrpt::poses::CPose2D d = mov->rawOdometryIncrementReading;
  odometry_ = Compose(odometry_.value_or(Pose2D{}), Pose2D{d.x(), d.y(), d.phi()});
}

uint64_t ReadRangeFrames(const std::string& path, const RawlogFrameOptions& options,
                         const std::function<void(const RangeFrame&)>& on_frame) {
  ObservationAdapter adapter(options);
  uint64_t frames = 0;
  io::ReadObservations(
      path, io::RawlogScanOptions{},
      [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& o) {
        if (auto f = adapter.Add(*o)) {
          ++frames;
          on_frame(*f);
        }
      },
      [&](uint64_t, const mrpt::obs::CAction& a) { adapter.AddAction(a); }, options.max_entries);
  return frames;
}

}  // namespace evermap::temporal
