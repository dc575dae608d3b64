// The data the temporal map consumes, without MRPT types: point clouds and
// one range observation (an RGB-D frame or a 2D scan).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"

namespace evermap::temporal {

using Cloud = std::vector<Eigen::Vector3f>;

// The 3D rigid transform of a floor pose (evermap/core/pose2d.h): rotation
// about +z, translation in the floor.
Eigen::Isometry3d ToIsometry(const Pose2D& pose);

// One range observation. `points_sensor` are in the sensor frame; the
// sensor sits at `sensor_on_robot` in the robot frame.
struct RangeFrame {
  Ticks stamp = 0;
  std::string sensor_label;
  Eigen::Isometry3d sensor_on_robot = Eigen::Isometry3d::Identity();
  Cloud points_sensor;
  std::optional<Pose2D> odometry;  // the robot's odometry pose at `stamp`, if known

  // The points in the robot frame.
  Cloud PointsOnRobot() const;
};

// Seconds since the Unix epoch (the absolute time base of the cell models).
inline double ToUnixSeconds(Ticks t) { return TicksToSeconds(t - kUnixEpochTicks); }

}  // namespace evermap::temporal
