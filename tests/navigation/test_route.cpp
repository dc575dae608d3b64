// Routes as written on the command line (navigation/route.h).
#include <gtest/gtest.h>

#include "evermap/core/error.h"
#include "evermap/navigation/route.h"

namespace evermap::navigation {
namespace {

// Nodes 0..5 two metres apart along x, node 5 back at the origin's side.
map::HybridMap Map() {
  map::HybridMap m;
  for (map::NodeId id = 0; id < 6; ++id) {
    m.nodes[id].id = id;
    m.graph.poses[id] = Pose2D{2.0 * id, id == 5 ? 3.0 : 0.0, 0.0};
  }
  return m;
}

std::string ErrorOf(std::string_view text) {
  try {
    ParseRoute(text, Map());
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(Route, RangesListsAndLoops) {
  const map::HybridMap m = Map();
  EXPECT_EQ(ParseRoute("0..3", m).nodes, (std::vector<map::NodeId>{0, 1, 2, 3}));
  EXPECT_EQ(ParseRoute("3..1", m).nodes, (std::vector<map::NodeId>{3, 2, 1}));
  EXPECT_EQ(ParseRoute("3,4,5", m).nodes, (std::vector<map::NodeId>{3, 4, 5}));
  EXPECT_EQ(ParseRoute("0..2,4,5", m).nodes, (std::vector<map::NodeId>{0, 1, 2, 4, 5}));
  const Route loop = ParseRoute("loop", m);
  EXPECT_EQ(loop.nodes, (std::vector<map::NodeId>{0, 1, 2, 3, 4, 5, 0}));
  EXPECT_TRUE(loop.closed());
  EXPECT_EQ(ParseRoute("", m).nodes, (std::vector<map::NodeId>{0, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(ParseRoute("0..5", m).closed());
}

TEST(Route, EdgeLengthsAreGraphDistances) {
  const Route r = ParseRoute("3,4,5,0", Map());
  ASSERT_EQ(r.edge_length_m.size(), 3u);
  EXPECT_DOUBLE_EQ(r.edge_length_m[0], 2.0);
  EXPECT_DOUBLE_EQ(r.edge_length_m[1], std::hypot(2.0, 3.0));
  EXPECT_DOUBLE_EQ(r.edge_length_m[2], std::hypot(10.0, 3.0));
}

TEST(Route, LegsAgainstTheTaughtDirectionAreReversed) {
  // Every node faces +x (yaw 0), as if taught driving from 0 to 5.
  const map::HybridMap m = Map();
  EXPECT_EQ(ParseRoute("0..3", m).leg_reversed, (std::vector<bool>{false, false, false}));
  EXPECT_EQ(ParseRoute("3..1", m).leg_reversed, (std::vector<bool>{true, true}));
  // 4 -> 5 bends 56 deg left of node 4's heading (still forward); 5 -> 0 runs back.
  EXPECT_EQ(ParseRoute("4,5,0", m).leg_reversed, (std::vector<bool>{false, true}));
}

TEST(Route, TextRoundTrips) {
  const map::HybridMap m = Map();
  for (const char* text : {"0..5", "3,4", "0..2,4,5", "5,3,1"}) {
    EXPECT_EQ(RouteText(ParseRoute(text, m)), text);
    EXPECT_EQ(ParseRoute(RouteText(ParseRoute(text, m)), m).nodes, ParseRoute(text, m).nodes);
  }
}

TEST(Route, BadRoutesNameTheProblem) {
  EXPECT_NE(ErrorOf("0..9").find("node 9 is not in the map (nodes 0..5)"), std::string::npos) << ErrorOf("0..9");
  EXPECT_NE(ErrorOf("7").find("node 7 is not in the map"), std::string::npos);
  EXPECT_NE(ErrorOf("a..3").find("\"a\" is not a node id"), std::string::npos);
  EXPECT_NE(ErrorOf("1,,2").find("\"\" is not a node id"), std::string::npos);
  EXPECT_NE(ErrorOf("2").find("at least two nodes"), std::string::npos);
  EXPECT_NE(ErrorOf("2,2,3").find("node 2 follows itself"), std::string::npos);
  EXPECT_NE(ErrorOf("-1..2").find("is not a node id"), std::string::npos);
  EXPECT_EQ(ErrorOf("0..3"), "");
  map::HybridMap holed = Map();
  holed.nodes.erase(3);
  holed.graph.poses.erase(3);
  try {
    ParseRoute("1..4", holed);
    ADD_FAILURE() << "a range over a missing node was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("node 3 of the range is not in the map"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace evermap::navigation
