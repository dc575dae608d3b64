// HybridMap: the whole map in memory - the pose graph (global level), the
// node table (local level: one spherical view + memory per node) and which
// days have been applied. Saved and loaded as a bundle (map_bundle.h).
//
// Invariant (checked by Validate): the node table and graph.poses have the
// same ids, every edge joins two existing nodes, graph.root is a node (when
// there are nodes), applied_days is strictly ascending, a node's day records
// ascend and its folded days (node.h) all precede them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/map/node.h"
#include "evermap/map/pose_graph.h"
#include "evermap/memory/memory_options.h"

namespace evermap::map {

struct HybridMap {
  memory::MemoryOptions memory_options;
  std::map<NodeId, MapNode> nodes;
  PoseGraph graph;
  // Day numbers already applied by a daily update, so a day is never
  // counted twice. A day number is floor((t - day_boundary) / 1 day) in UTC.
  std::vector<int64_t> applied_days;
  // Where the map came from, for `map info` (free text, e.g. the rawlog).
  std::string teach_source;
  Ticks created = 0;

  // The first violated invariant, or nullopt.
  std::optional<std::string> Validate() const;
  friend bool operator==(const HybridMap&, const HybridMap&) = default;
};

}  // namespace evermap::map
