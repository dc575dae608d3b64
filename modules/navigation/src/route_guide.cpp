#include "evermap/navigation/route_guide.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "evermap/core/angles.h"
#include "evermap/core/error.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::navigation {
namespace {

const config::OptionTable<RouteGuideOptions>& Table() {
  using config::Range;
  using O = RouteGuideOptions;
  static const config::OptionTable<O> table = {
      config::Integer("min_similarity", &O::min_similarity, Range::Closed(1, 100000)),
      config::Number("lateral_gain", &O::lateral_gain, Range::Closed(0.0, 1.0)),
      config::Number("goal_lateral_gain", &O::goal_lateral_gain, Range::Closed(0.0, 1.0)),
      config::Angle("max_correction_deg", &O::max_correction_rad, Range::Closed(0.0, 90.0)),
      config::Integer("pass_confirmations", &O::pass_confirmations, Range::Closed(1, 100)),
      config::Number("pass_min_fraction", &O::pass_min_fraction, Range::Closed(0.0, 1.0)),
      config::Number("pass_max_fraction", &O::pass_max_fraction, Range::Closed(1.0, 10.0)),
      config::Number("localise_timeout_s", &O::localise_timeout_s, Range::Closed(0.0, 3600.0)),
      config::Integer("seed", &O::seed, Range::NonNegative()),
  };
  return table;
}

std::optional<NodeHeading> Vote(const NodeMeasurement& m, int min_similarity) {
  if (!m.theta_rad || m.similarity < static_cast<uint32_t>(min_similarity)) return std::nullopt;
  return NodeHeading{*m.theta_rad, static_cast<double>(m.similarity)};
}

}  // namespace

RouteGuideOptions RouteGuideOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, Table());
}

std::optional<std::string> RouteGuideOptions::Validate() const {
  return config::ValidateOptions(*this, Table()).Error();
}

const char* GuideStateName(GuideState state) {
  switch (state) {
    case GuideState::kLocalising: return "localising";
    case GuideState::kFollowing: return "following";
    case GuideState::kArrived: return "arrived";
    case GuideState::kLost: return "lost";
  }
  return "?";
}

RouteGuide::RouteGuide(const map::HybridMap& map, Route route, map::ViewMode mode, RouteGuideOptions options,
                       HeadingOptions heading, const map::LocaliseOptions& localise,
                       const vision::MatchOptions& matching, const vision::RelativePoseOptions& pose)
    : localiser_(map, mode, localise, matching, pose),
      route_(std::move(route)),
      options_(options),
      matching_(matching),
      pose_(pose),
      filter_(heading) {
  if (auto e = options_.Validate()) throw ConfigError("[navigation_route] " + *e);
  if (auto e = heading.Validate()) throw ConfigError("[navigation_heading] " + *e);
  const auto& ids = localiser_.node_ids();
  for (map::NodeId id : route_.nodes) {
    const auto it = std::lower_bound(ids.begin(), ids.end(), id);
    if (it == ids.end() || *it != id) {
      throw UsageError("route node " + std::to_string(id) + " is not in the map");
    }
    reference_index_.push_back(static_cast<size_t>(it - ids.begin()));
  }
}

RouteGuide::~RouteGuide() = default;

size_t RouteGuide::nodes_reached() const {
  if (state_ == GuideState::kLocalising) return 0;
  if (state_ == GuideState::kLost && !last_odometry_) return 0;
  return leg_ + 1 + (state_ == GuideState::kArrived ? 1 : 0);
}

bool RouteGuide::approaching_goal() const {
  return state_ == GuideState::kFollowing && leg_ + 2 == route_.nodes.size() &&
         travelled_m_ >= options_.pass_min_fraction * route_.edge_length_m[leg_];
}

NodeMeasurement RouteGuide::Measure(size_t route_index, size_t leg, const vision::SphericalView& view) const {
  NodeMeasurement m = MeasureNode(route_.nodes[route_index], localiser_.reference(reference_index_[route_index]),
                                  view, matching_, pose_, options_.seed);
  if (route_.leg_reversed[leg]) {
    if (m.theta_rad) m.theta_rad = WrapToPi(*m.theta_rad + std::numbers::pi);
    if (m.passed) m.passed = !*m.passed;
  }
  return m;
}

GuideSample RouteGuide::Update(Ticks stamp, const Pose2D& odometry, const vision::SphericalView& view) {
  GuideSample s;
  s.stamp = stamp;
  if (!first_stamp_) first_stamp_ = stamp;
  if (state_ == GuideState::kLocalising) Localise(s, view);
  if (state_ == GuideState::kFollowing) Follow(s, odometry, view);
  s.state = state_;
  s.leg = leg_;
  s.travelled_m = travelled_m_;
  if (state_ == GuideState::kLocalising &&
      TicksToSeconds(stamp - *first_stamp_) > options_.localise_timeout_s) {
    state_ = s.state = GuideState::kLost;
    s.reason = "no route node reached min_similarity within localise_timeout_s";
  }
  return s;
}

void RouteGuide::Localise(GuideSample& s, const vision::SphericalView& view) {
  const map::LocaliseResult r = localiser_.Localise(view);
  for (const map::NodeCandidate& c : r.candidates) {
    if (c.similarity < static_cast<uint32_t>(options_.min_similarity)) break;
    const auto it = std::find(route_.nodes.begin(), route_.nodes.end() - 1, c.node);
    if (it == route_.nodes.end() - 1) continue;  // not on the route (or only as its goal)
    leg_ = static_cast<size_t>(it - route_.nodes.begin());
    s.localised_node = c.node;
    s.localised_similarity = c.similarity;
    state_ = GuideState::kFollowing;
    return;
  }
}

void RouteGuide::Follow(GuideSample& s, const Pose2D& odometry, const vision::SphericalView& view) {
  if (last_odometry_) travelled_m_ += Distance(*last_odometry_, odometry);
  last_odometry_ = odometry;

  s.current = Measure(leg_, leg_, view);
  s.next = Measure(leg_ + 1, leg_, view);
  const double edge = route_.edge_length_m[leg_];
  const bool last_leg = leg_ + 2 == route_.nodes.size();

  // Progression first: a panorama that shows node j passed already steers
  // by the next leg.
  if (travelled_m_ >= options_.pass_min_fraction * edge && s.next->passed.value_or(false)) {
    ++passed_in_a_row_;
  } else if (s.next->passed.has_value()) {
    passed_in_a_row_ = 0;
  }
  const int confirmations = last_leg ? 1 : options_.pass_confirmations;
  const bool passed = passed_in_a_row_ >= confirmations || travelled_m_ >= options_.pass_max_fraction * edge;
  if (passed) {
    s.advanced = true;
    passed_in_a_row_ = 0;
    travelled_m_ = 0.0;
    if (last_leg) {
      state_ = GuideState::kArrived;
      return;
    }
    ++leg_;
    s.current = route_.leg_reversed[leg_] == route_.leg_reversed[leg_ - 1] ? *s.next : Measure(leg_, leg_, view);
    s.next = Measure(leg_ + 1, leg_, view);
  }

  s.heading = filter_.Update(TicksToSeconds(s.stamp - *first_stamp_),
                             Vote(*s.current, options_.min_similarity), Vote(*s.next, options_.min_similarity));
  if (s.heading.status == HeadingStatus::kStop) {
    state_ = GuideState::kLost;
    s.reason = "neither node k nor j gave a heading for longer than max_hold_s";
    return;
  }
  s.correction_rad = 0.0;
  const double gain = approaching_goal() ? options_.goal_lateral_gain : options_.lateral_gain;
  if (gain > 0.0 && s.next->to_centre_rad && !s.next->passed.value_or(false)) {
    const auto blend = CombineHeadings(NodeHeading{s.heading.theta_rad, 1.0 - gain},
                                       NodeHeading{*s.next->to_centre_rad, gain});
    s.correction_rad = std::clamp(WrapToPi(blend->theta_rad - s.heading.theta_rad), -options_.max_correction_rad,
                                  options_.max_correction_rad);
  }
  s.desired_rad = WrapToPi(s.heading.theta_rad + s.correction_rad);
  s.desired_odom_rad = WrapToPi(odometry.yaw + s.desired_rad);
}

}  // namespace evermap::navigation
