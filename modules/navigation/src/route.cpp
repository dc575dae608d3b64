#include "evermap/navigation/route.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/text.h"

namespace evermap::navigation {
namespace {

[[noreturn]] void Bad(std::string_view text, const std::string& why) {
  throw UsageError("--route \"" + ShownText(text) + "\": " + why +
                   " (expected e.g. 0..9, 3,4,5, 0..4,7 or loop)");
}

map::NodeId ParseId(std::string_view route, std::string_view item, const map::HybridMap& map) {
  map::NodeId id = 0;
  const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), id);
  if (item.empty() || ec != std::errc() || end != item.data() + item.size()) {
    Bad(route, "\"" + ShownText(item) + "\" is not a node id");
  }
  if (!map.nodes.contains(id)) {
    Bad(route, "node " + std::to_string(id) + " is not in the map (nodes " +
                   std::to_string(map.nodes.begin()->first) + ".." + std::to_string(map.nodes.rbegin()->first) +
                   ")");
  }
  return id;
}

}  // namespace

Route ParseRoute(std::string_view text, const map::HybridMap& map) {
  if (map.nodes.empty()) Bad(text, "the map has no nodes");
  Route route;
  if (text == "loop" || text.empty()) {
    for (const auto& [id, node] : map.nodes) route.nodes.push_back(id);
    if (!text.empty()) route.nodes.push_back(route.nodes.front());
  } else {
    size_t start = 0;
    while (start <= text.size()) {
      const size_t comma = text.find(',', start);
      const std::string_view item = text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
      const size_t dots = item.find("..");
      if (dots == std::string_view::npos) {
        route.nodes.push_back(ParseId(text, item, map));
      } else {
        const map::NodeId a = ParseId(text, item.substr(0, dots), map);
        const map::NodeId b = ParseId(text, item.substr(dots + 2), map);
        const int step = a <= b ? 1 : -1;
        for (int64_t id = a;; id += step) {
          if (!map.nodes.contains(static_cast<map::NodeId>(id))) {
            Bad(text, "node " + std::to_string(id) + " of the range is not in the map");
          }
          route.nodes.push_back(static_cast<map::NodeId>(id));
          if (id == b) break;
        }
      }
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  if (route.nodes.size() < 2) Bad(text, "a route needs at least two nodes");
  for (size_t i = 0; i + 1 < route.nodes.size(); ++i) {
    if (route.nodes[i] == route.nodes[i + 1]) {
      Bad(text, "node " + std::to_string(route.nodes[i]) + " follows itself");
    }
    const Pose2D& a = map.graph.poses.at(route.nodes[i]);
    const Pose2D& b = map.graph.poses.at(route.nodes[i + 1]);
    route.edge_length_m.push_back(Distance(a, b));
    const double bearing = std::atan2(b.y - a.y, b.x - a.x);
    route.leg_reversed.push_back(std::abs(WrapToPi(bearing - a.yaw)) > 0.5 * std::numbers::pi);
  }
  return route;
}

std::string RouteText(const Route& route) {
  std::string out;
  size_t i = 0;
  while (i < route.nodes.size()) {
    size_t j = i;
    while (j + 1 < route.nodes.size() && route.nodes[j + 1] == route.nodes[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += std::to_string(route.nodes[i]);
    if (j > i) out += (j == i + 1 ? "," : "..") + std::to_string(route.nodes[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace evermap::navigation
