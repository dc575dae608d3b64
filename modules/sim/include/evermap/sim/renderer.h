// CPU ray casting of a Scene with Intel Embree: the panoramic camera, the
// RGB-D camera and range rays (sonar, laser). One Renderer per Scene; the
// BVH is built in the constructor and the Renderer is immutable afterwards,
// so one instance may be used from several threads.
//
// Output is bit-identical for the same scene and camera on the same machine.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "evermap/sim/scene.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/pinhole_camera.h"

namespace evermap::sim {

// A perspective camera looking along the +x axis of its body frame
// (MRPT/ROS body convention: x forward, y left, z up): the one pinhole model
// of vision/pinhole_camera.h, which the RGB image's features use too.
using PinholeCamera = vision::PinholeIntrinsics;

struct RgbdFrame {
  cv::Mat colour;  // CV_8UC3, BGR
  cv::Mat depth;   // CV_32FC1, metres along the optical (+x) axis; 0 = no return
};

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // need not be unit
};

struct RayHit {
  double range = 0.0;          // metres along the unit direction; +inf if no hit
  std::uint32_t object_id = 0; // Box::object_id of the hit; 0 if no hit
};

// Poses given to the renderer (cameras, ray origins) must be finite and
// within kPoseMarginM metres of the scene's bounding box (PoseRegion());
// anything else is a DataError naming the pose and the allowed region,
// raised before Embree sees it (far outside the world, float precision is
// gone and Embree aborts). Ray directions must be finite and ranges
// positive (not NaN).
class Renderer {
 public:
  static constexpr double kPoseMarginM = 1000.0;

  explicit Renderer(const Scene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Equirectangular panorama seen from `camera_pose` (camera body frame in
  // the world; the panorama's forward azimuth 0 is the body +x axis), using
  // the one pixel <-> bearing convention of vision::EquirectCamera.
  // CV_8UC3 BGR. Pixels that hit nothing are black.
  cv::Mat RenderPanorama(const Eigen::Isometry3d& camera_pose,
                         const vision::EquirectCamera& camera) const;
  // Per-pixel Box::object_id of the same panorama (CV_32SC1), for tests.
  cv::Mat RenderPanoramaIds(const Eigen::Isometry3d& camera_pose,
                            const vision::EquirectCamera& camera) const;

  // Colour and depth of a perspective camera; depth beyond max_range_m is 0.
  RgbdFrame RenderRgbd(const Eigen::Isometry3d& camera_pose, const PinholeCamera& camera,
                       double max_range_m) const;

  // First hit along each ray, world frame; ranges beyond max_range_m are +inf.
  std::vector<RayHit> Cast(const std::vector<Ray>& rays, double max_range_m) const;

  // The bounding box of the scene's boxes grown by kPoseMarginM on every
  // side (around the origin for an empty scene).
  const Eigen::AlignedBox3d& PoseRegion() const { return pose_region_; }
  // Throws DataError "<what>: position (x, y, z) m is outside the region
  // the renderer accepts: x in [..], y in [..], z in [..] m (the world's
  // bounding box plus 1000 m)" (or "... is not finite") unless `pose` is
  // finite and its position lies in PoseRegion(). `what` names the pose
  // for the user ("--pose 1e20,4.5,0", "camera pose").
  void CheckPose(const Eigen::Isometry3d& pose, const std::string& what) const;
  void CheckPosition(const Eigen::Vector3d& position, const std::string& what) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::AlignedBox3d pose_region_;
};

}  // namespace evermap::sim
