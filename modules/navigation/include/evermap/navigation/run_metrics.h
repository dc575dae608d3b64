// The figures of one route run (issue 14 item 5; Dayoub et al. §5-6), as
// pure functions over what the run logged: the driven trajectory, the path
// it should have followed, and the guide's samples.
//
// Which trajectory is scored is the caller's choice and is reported with
// the figures: the simulator scores the TRUE trajectory against the teach
// run's true path (kept beside the map for evaluation only); a real robot
// can only score its odometry against the teach run's odometry.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "evermap/navigation/route_guide.h"
#include "evermap/navigation/trajectory_metrics.h"

namespace evermap::navigation {

// How well the run's panoramas matched one route node.
struct NodeScore {
  map::NodeId node = 0;
  bool reached = false;
  uint32_t best_similarity = 0;   // the run's best view of the node (the paper's Fig. 8 figure)
  double mean_similarity = 0.0;   // over every panorama measured against it
  int panoramas = 0;              // panoramas measured against it (as k or j)
};

struct RunMetrics {
  double length_m = 0.0;          // eq. 5
  double bending_energy = 0.0;    // eq. 7, arc-length resampled (trajectory_metrics.h)
  double lateral_mean_m = 0.0;    // distance to the reference path
  double lateral_max_m = 0.0;
  double duration_s = 0.0;
  int collisions = 0;
  int avoidance_manoeuvres = 0;
  size_t nodes_reached = 0;       // of the route's nodes, in order
  std::vector<NodeScore> nodes;   // one per route position (a closed route's goal repeats its start)
  double path_similarity_mean = 0.0;  // S of the current node k over every following panorama
};

// Per route position: position i of the route is reached when i <
// nodes_reached; its similarities are those of the samples measured against
// it while it was the leg's k or j (by route position, so a closed route's
// start and goal are scored apart).
std::vector<NodeScore> ScoreNodes(const Route& route, std::span<const GuideSample> samples, size_t nodes_reached);

// Everything but collisions, manoeuvres and duration, which the caller
// counts. `reference` must not be empty.
RunMetrics ComputeRunMetrics(std::span<const Point2> driven, std::span<const Point2> reference, const Route& route,
                             std::span<const GuideSample> samples, size_t nodes_reached,
                             const MetricOptions& options = {});

}  // namespace evermap::navigation
