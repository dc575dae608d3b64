// Range sensors on the simulated robot, cast into the scene by the Renderer:
// a 16-sonar ring with a beam cone, and an optional planar laser. Ranges are
// returned in the sensor's own terms (metres; a beam with no echo within its
// maximum range reports the maximum range, as real sonars do).
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "evermap/sim/odometry_noise.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"

namespace evermap::sim {

// Where one sonar sits on the robot: position (body frame) and the yaw of
// its axis.
struct SonarMount {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

// The Pioneer P3 layout: front sonars at 90, 50, 30, 10, -10, -30, -50,
// -90 deg, rear ones at -90, -130, -150, -170, 170, 150, 130, 90 deg, on a
// ring of SonarOptions::ring_radius_m (rear ring mounted facing backwards).
std::vector<SonarMount> SonarRing(const SonarOptions& options);

// One noisy range per sonar of the ring, for the robot at `pose`. The beam
// is sampled by cone_rays x cone_rays rays across its cone; the shortest
// echo wins, like the first echo of an ultrasound pulse. The floor gives no
// echo (ultrasound reflects specularly off it at grazing incidence).
std::vector<double> SenseSonar(const Renderer& renderer, const Pose2& pose, const SonarOptions& options,
                               std::mt19937_64& rng);

// A planar laser scan, rays evenly spread over fov_rad centred on the body
// +x axis (counter-clockwise from -fov/2). No return = +inf.
std::vector<double> SenseLaser(const Renderer& renderer, const Pose2& pose, const LaserOptions& options,
                               std::mt19937_64& rng);

}  // namespace evermap::sim
