// The teach run's TRUE path, for scoring navigation runs against it (issue
// 14 item 5): the ground-truth poses of the teach run (the simulator's
// GROUND_TRUTH CObservationRobotPose, read through the source's side
// channel) and, per map node, the true pose where its teach panorama was
// taken (the ground-truth pose nearest in time to the node's stamp).
// Evaluation only: the navigator never sees it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/navigation/trajectory_metrics.h"

namespace evermap::io {
class ObservationSource;
}

namespace evermap::eval {

struct TaughtPath {
  std::vector<Ticks> stamps;
  std::vector<Pose2D> poses;           // true poses of the teach run, in time order
  std::map<map::NodeId, Pose2D> nodes;  // true pose of each map node's teach view
  std::vector<navigation::Point2> points() const;
};

// DataError naming the source when it has no ground-truth poses, or when a
// node's stamp is more than `max_gap_s` from every ground-truth pose.
TaughtPath ReadTaughtPath(io::ObservationSource& teach, const map::HybridMap& map, double max_gap_s = 1.0);

}  // namespace evermap::eval
