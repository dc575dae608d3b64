// Test helpers: keyframes (panorama features + odometry) from simulator
// observations, with the ground-truth pose of each keyframe kept aside for
// scoring (tests may read ground truth; the pipelines never do).
// Library evermap::test_sim_keyframes (tests/support/CMakeLists.txt).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/map/keyframe.h"
#include "evermap/vision/features.h"

namespace evermap::map::testing {

struct SimRun {
  std::vector<Keyframe> keyframes;
  std::vector<Pose2D> truth;  // ground-truth pose of keyframe i
};

// The simulator's panorama camera and the shipped feature settings.
vision::EquirectCamera SimCamera();
vision::FeatureOptions SimFeatures();

// Keyframes of a rawlog (PANO images, ODOMETRY, GROUND_TRUTH).
SimRun ReadSimRawlog(const std::string& path);

// Where each node of `map` was taken in the world: the ground-truth pose of
// the teach keyframe stamped at the node's creation (`teach` is the run the
// map was taught from). Nodes without such a keyframe are left out.
std::map<int, Pose2D> NodeTruePoses(const HybridMap& map, const SimRun& teach);

// Records `days` route days in the shipped office world (panoramas every
// 1.5 s, no sonar), starting at `start`, and turns them into keyframes.
SimRun RecordRouteDays(Ticks start, int days);

}  // namespace evermap::map::testing
