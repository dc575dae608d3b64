// Node progression of the route guide (route_guide.h) on rendered views: a
// three-node map along the route's south leg, panoramas every 0.2 m along it
// with exact odometry. The guide must localise at the first node, pass each
// node near where it is, and arrive at the last one; with one node's view
// changed beyond recognition, the odometry fallback carries it on.
#include <gtest/gtest.h>

#include <optional>

#include "evermap/navigation/route_guide.h"
#include "rendered_views.h"

namespace evermap::navigation {
namespace {

constexpr double kY = 4.5;
constexpr double kNodeX[3] = {7.0, 9.0, 11.0};

class GuideProgression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { office_ = new testing::RenderedOffice(); }
  static void TearDownTestSuite() {
    delete office_;
    office_ = nullptr;
  }

  // Nodes 0, 1, 2 facing east; `blind` (if set) gets the view of a far
  // corner of the office instead of its own.
  static map::HybridMap Map(std::optional<map::NodeId> blind = std::nullopt) {
    map::HybridMap m;
    for (map::NodeId id = 0; id < 3; ++id) {
      map::MapNode& n = m.nodes[id];
      n.id = id;
      n.static_view = id == blind ? office_->ViewAt(3.0, 10.0, 1.5) : office_->ViewAt(kNodeX[id], kY, 0.0);
      m.graph.poses[id] = Pose2D{kNodeX[id] - kNodeX[0], 0.0, 0.0};
    }
    return m;
  }

  struct Drive {
    std::vector<double> advanced_at_x;  // where each node was passed
    std::optional<map::NodeId> localised;
    std::vector<HeadingStatus> statuses;
    GuideState final_state = GuideState::kLocalising;
  };

  // Panoramas from x = 7.1 to 11.6 every 0.2 m, heading east, 0.05 m left of the line.
  static Drive DriveAlong(const map::HybridMap& m) {
    RouteGuide guide(m, ParseRoute("0..2", m), map::ViewMode::kStatic, RouteGuideOptions{}, HeadingOptions{},
                     map::LocaliseOptions{}, vision::MatchOptions{}, vision::RelativePoseOptions{});
    Drive d;
    Ticks t = ParseIsoUtc("2026-11-03T10:00");
    for (double x = 7.1; x < 11.61; x += 0.2, t += kTicksPerSecond) {
      const GuideSample s = guide.Update(t, Pose2D{x - kNodeX[0], 0.05, 0.0}, office_->ViewAt(x, kY + 0.05, 0.0));
      if (s.localised_node) d.localised = s.localised_node;
      if (s.advanced) d.advanced_at_x.push_back(x);
      if (s.state == GuideState::kFollowing) d.statuses.push_back(s.heading.status);
      d.final_state = s.state;
      if (s.state == GuideState::kArrived) break;
    }
    return d;
  }

  static testing::RenderedOffice* office_;
};

testing::RenderedOffice* GuideProgression::office_ = nullptr;

TEST_F(GuideProgression, PassesEachNodeWhereItIs) {
  const Drive d = DriveAlong(Map());
  ASSERT_TRUE(d.localised);
  EXPECT_EQ(*d.localised, 0u) << "global localisation: the start is at node 0";
  ASSERT_EQ(d.advanced_at_x.size(), 2u);
  // Passed within one panorama step (0.2 m) and the estimate's noise of the node.
  EXPECT_GE(d.advanced_at_x[0], kNodeX[1] - 0.05);
  EXPECT_LE(d.advanced_at_x[0], kNodeX[1] + 0.45);
  EXPECT_GE(d.advanced_at_x[1], kNodeX[2] - 0.05);
  EXPECT_LE(d.advanced_at_x[1], kNodeX[2] + 0.45);
  EXPECT_EQ(d.final_state, GuideState::kArrived);
  for (HeadingStatus s : d.statuses) EXPECT_EQ(s, HeadingStatus::kBoth);
}

TEST_F(GuideProgression, AnUnrecognisableNodeIsPassedByOdometry) {
  const Drive d = DriveAlong(Map(1));
  ASSERT_EQ(d.advanced_at_x.size(), 2u);
  // Node 1 never says "passed": the fallback fires at pass_max_fraction (1.5)
  // of the 2 m edge from the start at x = 7.1.
  EXPECT_NEAR(d.advanced_at_x[0], 7.1 + 1.5 * 2.0, 0.21);
  EXPECT_EQ(d.final_state, GuideState::kArrived);
  // While node 1 was j (and then k), only the other node voted.
  EXPECT_NE(std::find(d.statuses.begin(), d.statuses.end(), HeadingStatus::kOneNode), d.statuses.end());
}

}  // namespace
}  // namespace evermap::navigation
