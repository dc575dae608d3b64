// Test helper: the simulated office at one time, and the features of a
// panorama rendered with the robot at a chosen true pose (the shipped camera
// and feature settings, sim_keyframes.h), for tests of the navigation
// module's geometry on realistic views.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "evermap/core/time.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/renderer.h"
#include "evermap/sim/rig_options.h"
#include "evermap/sim/world.h"
#include "evermap/vision/features.h"
#include "evermap/vision/image_view.h"
#include "sim_keyframes.h"

namespace evermap::navigation::testing {

class RenderedOffice {
 public:
  explicit RenderedOffice(const std::string& at = "2026-11-03T10:00")
      : world_(sim::World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini")),
        scene_(world_.SceneAt(ParseIsoUtc(at))),
        renderer_(scene_),
        camera_(map::testing::SimCamera()),
        extractor_(map::testing::SimFeatures()) {}

  vision::SphericalView ViewAt(double x, double y, double yaw) {
    const cv::Mat image = renderer_.RenderPanorama(
        sim::MountPose(Eigen::Vector3d(x, y, yaw), 0.0, sim::PanoramaOptions{}.mount_height_m), camera_);
    return extractor_.Extract(vision::ImageView{image.data, image.cols, image.rows, 3, image.step}, camera_);
  }
  const vision::EquirectCamera& camera() const { return camera_; }

 private:
  sim::World world_;
  sim::Scene scene_;
  sim::Renderer renderer_;
  vision::EquirectCamera camera_;
  vision::FeatureExtractor extractor_;
};

}  // namespace evermap::navigation::testing
