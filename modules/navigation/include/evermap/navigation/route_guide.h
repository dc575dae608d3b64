// The route's guide: from each panorama (and the odometry at its capture),
// which leg of the route the robot is on and the heading it should take
// (Dayoub et al. §4.3 and §6). Shared by the closed-loop navigator
// (route_navigator.h) and the open-loop `evermap heading` over a recorded run.
//
// 1. Global localisation (the paper: the node with the highest similarity):
//    the first panorama is localised against every node of the map
//    (map::Localiser); the robot starts on the leg that leaves the best
//    route node (its first occurrence on the route). Until a panorama
//    localises, the guide stays kLocalising; after localise_timeout_s it is
//    kLost.
// 2. Heading (eq. 1-2): the panorama is measured against the reference views
//    of the leg's nodes k (last reached) and j (next) (node_measurement.h);
//    a node with an accepted pose and S >= min_similarity votes theta with
//    weight S; HeadingFilter combines the votes and holds the last heading for
//    at most max_hold_s without a vote, then the guide is kLost.
// 3. Lateral correction (beyond the paper): the translation direction of
//    E = [t]x R towards node j gives the bearing of j's centre; the desired
//    heading is the circular mean of the paper's heading (weight 1 - g) and
//    that bearing (weight g), g = lateral_gain, the change clamped to
//    +-max_correction_deg. g = 0 is the paper's rule. Only while the robot
//    has not passed j (a node behind the robot would turn it round). On the
//    second half of the last leg g = goal_lateral_gain (default 1: home onto
//    the goal's centre, so the run ends at the node, not beside it).
// 4. Progression, k -> j, when the robot has passed node j. Evidence: the
//    translation to j says the robot is ahead of j along j's reference
//    heading (t.x > 0 in j's frame) on pass_confirmations consecutive
//    panoramas, counted only once the odometry distance travelled on the
//    leg reaches pass_min_fraction of the edge length (the map's pose graph
//    distance k-j) - so one bad estimate near k cannot skip a node; or, as
//    a fallback when j's view has changed beyond recognition, the travelled
//    distance reaches pass_max_fraction of the edge. Why not "S_j overtakes
//    S_k": similarities fluctuate with clutter and people and cross near the
//    middle of the edge, not at the node; the passing test is geometric and
//    lands at the node. The goal (the route's last node) is reached on its
//    first "passed" panorama (no confirmation, so the robot stops at the
//    node rather than a camera period or two beyond it; the navigator also
//    slows down for it, approaching_goal()), or by the same odometry
//    fallback: kArrived.
// 5. Reversed legs (route.h: driving against the taught direction): the
//    nodes' orientations are turned by 180 deg (theta + pi) and "passed j"
//    means behind j along its reference heading (t.x < 0).
// The guide reads no ground truth: views, odometry and the map only.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/core/time.h"
#include "evermap/map/localiser.h"
#include "evermap/navigation/node_measurement.h"
#include "evermap/navigation/route.h"
#include "evermap/navigation/visual_heading.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::navigation {

// [navigation_route]
struct RouteGuideOptions {
  int min_similarity = 10;          // a node's vote needs at least this many inliers
  double lateral_gain = 0.5;        // g in [0, 1]; 0 = the paper's rule
  double goal_lateral_gain = 1.0;   // g while approaching the goal: home onto the last node
  double max_correction_rad = 0.78539816339744828;  // 45 deg (key max_correction_deg)
  int pass_confirmations = 1;       // consecutive "passed j" panoramas
  double pass_min_fraction = 0.5;   // of the edge, before visual evidence counts
  double pass_max_fraction = 1.5;   // odometry fallback
  double localise_timeout_s = 10.0;  // no localisation for this long: lost
  uint64_t seed = 1;                // RANSAC, re-seeded per measurement
  static RouteGuideOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class GuideState { kLocalising, kFollowing, kArrived, kLost };
const char* GuideStateName(GuideState state);

// What one panorama gave.
struct GuideSample {
  Ticks stamp = 0;
  GuideState state = GuideState::kLocalising;
  bool advanced = false;        // the robot passed a node with this panorama
  size_t leg = 0;               // k = route.nodes[leg], j = route.nodes[leg + 1]
  std::optional<NodeMeasurement> current, next;  // k and j (not while localising)
  std::optional<map::NodeId> localised_node;     // global localisation's pick (first sample)
  uint32_t localised_similarity = 0;
  HeadingDecision heading;      // eq. 1-2 with refusals and hold
  double correction_rad = 0.0;  // lateral term
  double desired_rad = 0.0;     // heading.theta + correction, relative to the robot at capture
  double desired_odom_rad = 0.0;  // the same in the odometry frame
  double travelled_m = 0.0;     // odometry distance on the leg so far
  std::string reason;           // why kLost
};

class RouteGuide {
 public:
  // Builds the reference views (static or adaptive) of every node of `map`.
  // ConfigError for invalid options.
  RouteGuide(const map::HybridMap& map, Route route, map::ViewMode mode, RouteGuideOptions options,
             HeadingOptions heading, const map::LocaliseOptions& localise,
             const vision::MatchOptions& matching, const vision::RelativePoseOptions& pose);
  ~RouteGuide();

  // One panorama's view, captured at `stamp` with the robot at `odometry`.
  // Stamps must not decrease. After kArrived or kLost, returns that state.
  GuideSample Update(Ticks stamp, const Pose2D& odometry, const vision::SphericalView& view);

  GuideState state() const { return state_; }
  const Route& route() const { return route_; }
  size_t leg() const { return leg_; }
  // Route nodes passed so far (the start node counts once localised).
  size_t nodes_reached() const;
  // On the last leg, past pass_min_fraction of it: the goal is near.
  bool approaching_goal() const;

 private:
  // Node `route_index` measured for travel along leg `leg`'s direction.
  NodeMeasurement Measure(size_t route_index, size_t leg, const vision::SphericalView& view) const;
  void Localise(GuideSample& s, const vision::SphericalView& view);
  void Follow(GuideSample& s, const Pose2D& odometry, const vision::SphericalView& view);

  map::Localiser localiser_;
  Route route_;
  RouteGuideOptions options_;
  vision::MatchOptions matching_;
  vision::RelativePoseOptions pose_;
  HeadingFilter filter_;
  std::vector<size_t> reference_index_;  // per route position: index into localiser_.reference()
  GuideState state_ = GuideState::kLocalising;
  std::optional<Ticks> first_stamp_;
  size_t leg_ = 0;
  std::optional<Pose2D> last_odometry_;
  double travelled_m_ = 0.0;
  int passed_in_a_row_ = 0;
};

}  // namespace evermap::navigation
