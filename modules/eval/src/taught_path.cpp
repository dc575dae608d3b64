#include "evermap/eval/taught_path.h"

#include <algorithm>
#include <cmath>

#include <mrpt/obs/CObservationRobotPose.h>

#include "evermap/core/error.h"
#include "evermap/io/observation_source.h"

namespace evermap::eval {

std::vector<navigation::Point2> TaughtPath::points() const {
  std::vector<navigation::Point2> out;
  out.reserve(poses.size());
  for (const Pose2D& p : poses) out.push_back({p.x, p.y});
  return out;
}

TaughtPath ReadTaughtPath(io::ObservationSource& teach, const map::HybridMap& map, double max_gap_s) {
  TaughtPath path;
  teach.Run([](const io::SourceItem&) {},
            [&](const io::GroundTruthItem& item) {
              const auto* pose = dynamic_cast<const mrpt::obs::CObservationRobotPose*>(item.observation);
              if (!pose) return;
              const Ticks t = item.observation->timestamp.time_since_epoch().count();
              if (!path.stamps.empty() && t < path.stamps.back()) return;  // keep time order
              const auto mean = pose->pose.getMeanVal();
              path.stamps.push_back(t);
              path.poses.push_back(Pose2D{mean.x(), mean.y(), mean.yaw()});
            });
  if (path.poses.empty()) {
    throw DataError(teach.Name() + ": no ground-truth poses (GROUND_TRUTH CObservationRobotPose) to score against");
  }
  for (const auto& [id, node] : map.nodes) {
    const auto it = std::lower_bound(path.stamps.begin(), path.stamps.end(), node.created);
    size_t best = static_cast<size_t>(std::min(it - path.stamps.begin(),
                                               static_cast<std::ptrdiff_t>(path.stamps.size() - 1)));
    if (best > 0 && std::llabs(path.stamps[best - 1] - node.created) < std::llabs(path.stamps[best] - node.created)) {
      --best;
    }
    if (std::abs(TicksToSeconds(path.stamps[best] - node.created)) > max_gap_s) {
      throw DataError(teach.Name() + ": no ground-truth pose within " + std::to_string(max_gap_s) +
                      " s of node " + std::to_string(id) + "'s teach view: is this the map's teach run?");
    }
    path.nodes[id] = path.poses[best];
  }
  return path;
}

}  // namespace evermap::eval
