// A taught route to re-drive: the map's nodes in driving order.
//
// Written as on the command line (`--route`):
//   "0..9"      the nodes 0, 1, ..., 9 (a descending range "9..0" drives back)
//   "3,4,5"     a list; items may mix: "0..4,7,8"
//   "loop"      every node of the map in ascending id order, then the first
//               again (the route closes on itself)
//   ""          every node of the map in ascending id order (the default)
// Every node must exist in the map, consecutive nodes must differ and a
// route has at least two nodes. The edge lengths (for node progression)
// are the distances between the nodes' poses in the map's pose graph. A leg
// k -> j is reversed when it runs against the direction the route was taught
// in: the bearing from k to j (map frame) is more than 90 deg from node k's
// reference heading (e.g. every leg of "9..0"; the loop's closing leg 9 -> 0
// is not).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "evermap/map/hybrid_map.h"

namespace evermap::navigation {

struct Route {
  std::vector<map::NodeId> nodes;   // driving order, >= 2
  std::vector<double> edge_length_m;  // edge_length_m[i]: nodes[i] -> nodes[i+1]
  std::vector<bool> leg_reversed;     // leg_reversed[i]: nodes[i] -> nodes[i+1] runs against the teach direction
  bool closed() const { return nodes.size() > 2 && nodes.front() == nodes.back(); }
};

// UsageError naming the text and what was expected (an unknown node, a
// malformed range, repeated consecutive nodes, fewer than two nodes).
Route ParseRoute(std::string_view text, const map::HybridMap& map);

// "0..9" style text of a route, for reports.
std::string RouteText(const Route& route);

}  // namespace evermap::navigation
