#include "evermap/map/hybrid_map.h"

#include <algorithm>

namespace evermap::map {

void FoldedDays::Fold(const DayRecord& r) {
  first_day = days == 0 ? r.day : std::min(first_day, r.day);
  last_day = days == 0 ? r.day : std::max(last_day, r.day);
  ++days;
  static_matches += r.static_matches;
  adaptive_matches += r.adaptive_matches;
  added += r.added;
  promoted += r.promoted;
  forgotten += r.forgotten;
}

std::optional<std::string> HybridMap::Validate() const {
  if (nodes.size() != graph.poses.size()) {
    return "the node table has " + std::to_string(nodes.size()) + " nodes, the pose graph " +
           std::to_string(graph.poses.size());
  }
  for (const auto& [id, node] : nodes) {
    if (node.id != id) return "node table entry " + std::to_string(id) + " holds node " + std::to_string(node.id);
    if (!graph.poses.contains(id)) return "node " + std::to_string(id) + " has no pose in the graph";
    if (node.adaptive.memory().options() != memory_options) {
      return "node " + std::to_string(id) + " uses other memory stages than the map";
    }
    const FoldedDays& f = node.folded;
    if (f.days > 0 && (f.first_day > f.last_day || (!node.days.empty() && f.last_day >= node.days.front().day))) {
      return "node " + std::to_string(id) + ": folded days do not precede the day records";
    }
    for (size_t d = 1; d < node.days.size(); ++d) {
      if (node.days[d - 1].day >= node.days[d].day) {
        return "node " + std::to_string(id) + ": day records are not ascending";
      }
    }
  }
  if (!nodes.empty() && !nodes.contains(graph.root)) {
    return "the graph root " + std::to_string(graph.root) + " is not a node";
  }
  for (size_t i = 0; i < graph.edges.size(); ++i) {
    const GraphEdge& e = graph.edges[i];
    if (!nodes.contains(e.from) || !nodes.contains(e.to) || e.from == e.to) {
      return "edge " + std::to_string(i) + " (" + std::to_string(e.from) + " -> " +
             std::to_string(e.to) + ") does not join two distinct nodes";
    }
  }
  for (size_t i = 1; i < applied_days.size(); ++i) {
    if (applied_days[i - 1] >= applied_days[i]) return "applied days are not strictly ascending";
  }
  return std::nullopt;
}

}  // namespace evermap::map
