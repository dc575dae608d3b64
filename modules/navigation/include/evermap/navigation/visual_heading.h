// The desired heading from two nodes' views (Dayoub et al. §4.3, eq. 1-2).
//
// For the current node k and the next node j of the route, the relative pose
// of the current panorama to each node's reference view gives the relative
// orientations theta_k, theta_j between the robot's heading and the nodes'
// reference orientations (radians, counter-clockwise) and the similarities
// S_k, S_j (verified matches). The weights are
//     w_k = S_k / (S_k + S_j),   w_j = S_j / (S_k + S_j)          (eq. 1)
// and the paper's weighted sum theta_r = w_k theta_k + w_j theta_j (eq. 2) is
// taken as the weighted circular mean
//     theta_r = atan2(w_k sin theta_k + w_j sin theta_j, w_k cos theta_k + w_j cos theta_j),
// which equals eq. 2 when the angles are close and stays right across +-180 deg
// (the sum of -179 deg and 179 deg is 0, their circular mean 180 deg).
//
// Refusals: a node whose pose could not be estimated (or whose similarity is
// 0) gives no vote; with one vote left, its angle is the heading. With none,
// HeadingFilter holds the last heading for at most max_hold_s, then says stop.
#pragma once

#include <optional>
#include <string>

namespace evermap::config {
class IniSection;
}

namespace evermap::navigation {

// One node's vote: nullopt when the relative pose was refused.
struct NodeHeading {
  double theta_rad = 0.0;
  double similarity = 0.0;  // S >= 0
};

struct HeadingEstimate {
  double theta_rad = 0.0;  // in [-pi, pi)
  double weight_current = 0.0;  // w_k (0 when k gave no vote)
  double weight_next = 0.0;     // w_j
};

// Eq. 1-2 as a circular mean; nullopt when neither node gives a vote.
// std::invalid_argument for a negative or non-finite similarity or angle.
std::optional<HeadingEstimate> CombineHeadings(const std::optional<NodeHeading>& current,
                                               const std::optional<NodeHeading>& next);

struct HeadingOptions {
  double max_hold_s = 2.0;  // how long the last heading is held without any vote
  static HeadingOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

enum class HeadingStatus {
  kBoth,     // both nodes voted
  kOneNode,  // one node voted
  kHolding,  // no vote: the last heading, held
  kStop,     // no vote for longer than max_hold_s (or never a heading): stop and report
};
const char* HeadingStatusName(HeadingStatus status);

struct HeadingDecision {
  HeadingStatus status = HeadingStatus::kStop;
  double theta_rad = 0.0;  // valid unless kStop
  double weight_current = 0.0;
  double weight_next = 0.0;
};

// Keeps the last heading over control steps at times t_s (seconds, any origin,
// non-decreasing).
class HeadingFilter {
 public:
  explicit HeadingFilter(HeadingOptions options = {});
  HeadingDecision Update(double t_s, const std::optional<NodeHeading>& current,
                         const std::optional<NodeHeading>& next);
  // Forget the held heading (e.g. after the route advanced to the next node).
  void Reset() { last_.reset(); }

 private:
  HeadingOptions options_;
  std::optional<HeadingEstimate> last_;
  double last_t_s_ = 0.0;
};

}  // namespace evermap::navigation
