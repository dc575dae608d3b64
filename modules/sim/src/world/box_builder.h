// Small helpers to place boxes in local frames (a desk, a chair, a shelf),
// and the 2-D footprint distance used for clearance checks.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "evermap/sim/scene.h"

namespace evermap::sim::world {

// A planar frame: origin (x, y) on the floor, rotated by yaw about +z.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& local) const;
  // This frame composed with a frame given in it.
  Pose2 Compose(const Pose2& local) const;
};

Material Mat(Texture texture, float r, float g, float b, std::uint32_t seed = 0,
             float pattern_scale_m = 0.1f);

// A box with centre `local_centre` (x, y in `frame`, z above the floor),
// half sizes `half` along axes rotated by `local_yaw` in the frame.
Box LocalBox(const Pose2& frame, const Eigen::Vector3d& local_centre, const Eigen::Vector3d& half,
             const Material& material, std::uint32_t object_id, double local_yaw = 0.0);

// An axis-aligned box between two corners.
Box AxisBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Material& material,
            std::uint32_t object_id);

// Distance on the floor plane from p to the box's footprint (0 inside).
double FootprintDistance(const Box& box, const Eigen::Vector2d& p);

// Whether the box's height range [z-, z+] intersects [z_lo, z_hi].
bool SpansHeight(const Box& box, double z_lo, double z_hi);

}  // namespace evermap::sim::world
