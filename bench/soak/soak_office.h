// The seeded office of the map soak (soak_map.h describes the model): the
// features one node's surroundings hold on a given day, and the panorama
// features a view from some pose sees of them.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "evermap/core/pose2d.h"
#include "evermap/vision/spherical_view.h"

namespace evermap::soak {

struct OfficeFeature {
  Eigen::Vector3d position_m;             // world frame, camera height = 0
  std::array<uint8_t, 32> descriptor{};   // as first described
  int last_day = 0;                       // transient: visible through this day
  bool on = true;                         // movable: present today
};

class OfficeNode {
 public:
  // The node's office at day 0, drawn from `rng`.
  OfficeNode(const Pose2D& pose, std::mt19937_64& rng);

  const Pose2D& pose() const { return pose_; }
  // Advances the office to `day` (> the previous day): movable features
  // switch, a rearrangement may happen, transients expire, new ones appear.
  void Step(int day, std::mt19937_64& rng);
  // What a panorama taken at `camera` (world frame) sees today.
  vision::SphericalView View(const Pose2D& camera, std::mt19937_64& rng) const;

  size_t core_count() const { return core_.size(); }
  size_t movable_on() const;
  size_t transient_count() const { return transient_.size(); }
  uint64_t features_created() const { return created_; }

 private:
  OfficeFeature NewFeature(std::mt19937_64& rng);
  Pose2D pose_;
  std::vector<OfficeFeature> core_, movable_, transient_;
  uint64_t created_ = 0;
};

// The camera of the soak's panoramas (ini/map.ini [vision_camera]).
vision::EquirectCamera SoakCamera();

}  // namespace evermap::soak
