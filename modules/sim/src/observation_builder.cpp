#include "observation_builder.h"

#include <cmath>
#include <limits>

#include <mrpt/img/CImage.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include "evermap/sim/range_sensors.h"

namespace evermap::sim::detail {

using mrpt::poses::CPose3D;

mrpt::Clock::time_point ToTimePoint(Ticks t) { return mrpt::Clock::time_point(mrpt::Clock::duration(t)); }

mrpt::obs::CObservationImage::Ptr MakePanorama(const cv::Mat& bgr, Ticks t, const PanoramaOptions& o) {
  auto obs = mrpt::obs::CObservationImage::Create();
  obs->sensorLabel = o.label;
  obs->timestamp = ToTimePoint(t);
  obs->image = mrpt::img::CImage(bgr, mrpt::img::DEEP_COPY);
  obs->cameraPose = CPose3D(0, 0, o.mount_height_m, 0, 0, 0);
  // An equirectangular image has no pinhole intrinsics; only its size is
  // meaningful here (the elevation band is in ini/sim.ini and the README).
  obs->cameraParams.ncols = static_cast<uint32_t>(o.width);
  obs->cameraParams.nrows = static_cast<uint32_t>(o.height);
  return obs;
}

mrpt::obs::CObservation3DRangeScan::Ptr MakeRgbd(const RgbdFrame& frame, Ticks t, const RgbdOptions& o,
                                                 std::mt19937_64& rng) {
  auto obs = mrpt::obs::CObservation3DRangeScan::Create();
  obs->sensorLabel = o.label;
  obs->timestamp = ToTimePoint(t);
  obs->sensorPose = CPose3D(o.mount_x_m, 0, o.mount_height_m, 0, 0, 0);
  obs->maxRange = static_cast<float>(o.max_range_m);
  const PinholeCamera& k = o.camera;
  for (auto* params : {&obs->cameraParams, &obs->cameraParamsIntensity}) {
    params->ncols = static_cast<uint32_t>(k.width);
    params->nrows = static_cast<uint32_t>(k.height);
    params->setIntrinsicParamsFromValues(k.fx, k.fy, k.cx, k.cy);
  }
  obs->hasIntensityImage = true;
  obs->intensityImage = mrpt::img::CImage(frame.colour, mrpt::img::DEEP_COPY);
  obs->intensityImageChannel = mrpt::obs::CObservation3DRangeScan::CH_VISIBLE;

  obs->hasRangeImage = true;
  obs->range_is_depth = true;
  obs->rangeUnits = 0.001f;
  obs->rangeImage_setSize(k.height, k.width);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int v = 0; v < k.height; ++v) {
    const float* row = frame.depth.ptr<float>(v);
    for (int u = 0; u < k.width; ++u) {
      double z = row[u];
      if (z > 0) z = std::max(0.0, z + o.depth_noise_per_m2 * z * z * normal(rng));
      const double mm = std::round(z * 1000.0);
      obs->rangeImage(v, u) = mm > 0 && mm < 65535 && z <= o.max_range_m ? static_cast<uint16_t>(mm) : 0;
    }
  }
  if (o.store_points) {
    // Sensor frame of MRPT's 3D range scans: +x along the optical axis.
    std::vector<float> xs, ys, zs;
    std::vector<uint16_t> us, vs;
    for (int v = 0; v < k.height; v += o.points_decimation) {
      for (int u = 0; u < k.width; u += o.points_decimation) {
        const uint16_t mm = obs->rangeImage(v, u);
        if (mm == 0) continue;
        const double x = mm * 0.001;
        xs.push_back(static_cast<float>(x));
        ys.push_back(static_cast<float>(-(u - k.cx) * x / k.fx));
        zs.push_back(static_cast<float>(-(v - k.cy) * x / k.fy));
        us.push_back(static_cast<uint16_t>(u));
        vs.push_back(static_cast<uint16_t>(v));
      }
    }
    obs->hasPoints3D = true;
    obs->resizePoints3DVectors(xs.size());
    obs->points3D_x = std::move(xs);
    obs->points3D_y = std::move(ys);
    obs->points3D_z = std::move(zs);
    obs->points3D_idxs_x = std::move(us);
    obs->points3D_idxs_y = std::move(vs);
  }
  return obs;
}

mrpt::obs::CObservationRange::Ptr MakeSonar(const std::vector<double>& ranges, Ticks t,
                                            const SonarOptions& o) {
  auto obs = mrpt::obs::CObservationRange::Create();
  obs->sensorLabel = o.label;
  obs->timestamp = ToTimePoint(t);
  obs->minSensorDistance = 0.0f;
  obs->maxSensorDistance = static_cast<float>(o.max_range_m);
  obs->sensorConeApperture = static_cast<float>(o.cone_rad);
  const std::vector<SonarMount> ring = SonarRing(o);
  for (size_t i = 0; i < ring.size() && i < ranges.size(); ++i) {
    mrpt::obs::CObservationRange::TMeasurement m;
    m.sensorID = static_cast<int32_t>(i);
    m.sensorPose = mrpt::math::TPose3D(ring[i].position.x(), ring[i].position.y(), ring[i].position.z(),
                                       ring[i].yaw, 0, 0);
    m.sensedDistance = static_cast<float>(ranges[i]);
    obs->sensedData.push_back(m);
  }
  return obs;
}

mrpt::obs::CObservation2DRangeScan::Ptr MakeLaser(const std::vector<double>& ranges, Ticks t,
                                                  const LaserOptions& o) {
  auto obs = mrpt::obs::CObservation2DRangeScan::Create();
  obs->sensorLabel = o.label;
  obs->timestamp = ToTimePoint(t);
  obs->sensorPose = CPose3D(o.mount_x_m, 0, o.mount_height_m, 0, 0, 0);
  obs->aperture = static_cast<float>(o.fov_rad);
  obs->maxRange = static_cast<float>(o.max_range_m);
  obs->rightToLeft = true;
  obs->stdError = static_cast<float>(o.noise_std_m);
  obs->resizeScan(ranges.size());
  for (size_t i = 0; i < ranges.size(); ++i) {
    const bool valid = std::isfinite(ranges[i]);
    obs->setScanRange(i, valid ? static_cast<float>(ranges[i]) : static_cast<float>(o.max_range_m));
    obs->setScanRangeValidity(i, valid);
  }
  return obs;
}

mrpt::obs::CObservationOdometry::Ptr MakeOdometry(const Pose2& odometry, double v_mps, double w_rad_s,
                                                  Ticks t, const std::string& label) {
  auto obs = mrpt::obs::CObservationOdometry::Create();
  obs->sensorLabel = label;
  obs->timestamp = ToTimePoint(t);
  obs->odometry = mrpt::poses::CPose2D(odometry.x(), odometry.y(), odometry.z());
  obs->hasVelocities = true;
  obs->velocityLocal = mrpt::math::TTwist2D(v_mps, 0.0, w_rad_s);
  return obs;
}

mrpt::obs::CObservationRobotPose::Ptr MakeGroundTruth(const Pose2& pose, Ticks t) {
  auto obs = mrpt::obs::CObservationRobotPose::Create();
  obs->sensorLabel = kGroundTruthLabel;
  obs->timestamp = ToTimePoint(t);
  obs->pose.mean = CPose3D(pose.x(), pose.y(), 0.0, pose.z(), 0.0, 0.0);
  obs->pose.cov.setZero();
  return obs;
}

mrpt::obs::CObservationComment::Ptr MakePlaceLabel(const std::string& place, Ticks t) {
  auto obs = mrpt::obs::CObservationComment::Create();
  obs->sensorLabel = kPlaceLabel;
  obs->timestamp = ToTimePoint(t);
  obs->text = place;
  return obs;
}

}  // namespace evermap::sim::detail
