#include "evermap/sim/route_follower.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace evermap::sim {

RouteFollower::RouteFollower(std::vector<Eigen::Vector2d> loop, double lookahead_m)
    : loop_(std::move(loop)), lookahead_m_(lookahead_m) {
  assert(loop_.size() >= 2);
  cumulative_.push_back(0.0);
  for (size_t i = 0; i < loop_.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + (loop_[(i + 1) % loop_.size()] - loop_[i]).norm());
  }
  length_m_ = cumulative_.back();
}

size_t RouteFollower::SegmentAt(double s) const {
  s = std::fmod(s, length_m_);
  if (s < 0) s += length_m_;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  return std::min<size_t>(static_cast<size_t>(it - cumulative_.begin()) - 1, loop_.size() - 1);
}

Eigen::Vector2d RouteFollower::PointAt(double s) const {
  const size_t i = SegmentAt(s);
  double local = std::fmod(s, length_m_);
  if (local < 0) local += length_m_;
  local -= cumulative_[i];
  return loop_[i] + local * TangentAt(s);
}

Eigen::Vector2d RouteFollower::TangentAt(double s) const {
  const size_t i = SegmentAt(s);
  return (loop_[(i + 1) % loop_.size()] - loop_[i]).normalized();
}

Pose2 RouteFollower::StartPose() const {
  const Eigen::Vector2d t = TangentAt(0.0);
  return {loop_[0].x(), loop_[0].y(), std::atan2(t.y(), t.x())};
}

Eigen::Vector2d RouteFollower::Control(const Pose2& pose, double speed_mps, double max_turn_rate_rad_s,
                                       double lateral_offset_m) {
  // Project onto the loop near the current progress (a window keeps the
  // projection from jumping to another part of the loop where it passes close).
  const Eigen::Vector2d p = pose.head<2>();
  double best_s = progress_m_, best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < loop_.size(); ++i) {
    const Eigen::Vector2d a = loop_[i], b = loop_[(i + 1) % loop_.size()];
    const double seg = (b - a).norm();
    const double u = std::clamp((p - a).dot(b - a) / (seg * seg), 0.0, 1.0);
    double s = cumulative_[i] + u * seg;
    // Unwrap to the lap nearest the current progress.
    s += length_m_ * std::round((progress_m_ - s) / length_m_);
    if (s < progress_m_ - 0.5 || s > progress_m_ + 1.5) continue;
    const double d = (a + u * (b - a) - p).norm();
    if (d < best_d) best_d = d, best_s = s;
  }
  progress_m_ = std::max(progress_m_, best_s);
  if (done()) return {0.0, 0.0};

  const double target_s = std::min(progress_m_ + lookahead_m_, length_m_);
  const Eigen::Vector2d tangent = TangentAt(target_s);
  const Eigen::Vector2d target =
      PointAt(target_s) + lateral_offset_m * Eigen::Vector2d(-tangent.y(), tangent.x());
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d d = target - p;
  const double dx = c * d.x() + s * d.y(), dy = -s * d.x() + c * d.y();
  const double alpha = std::atan2(dy, dx);
  // Slow down for sharp turns; turn on the spot when the target is behind.
  const double v = std::abs(alpha) > 1.2 ? 0.0 : speed_mps * std::max(0.25, std::cos(alpha));
  const double dist2 = std::max(dx * dx + dy * dy, 1e-6);
  double w = v > 0 ? v * 2.0 * dy / dist2 : std::copysign(0.6 * max_turn_rate_rad_s, alpha);
  // Slow down near the end of the lap so it closes without overshoot.
  const double remaining = length_m_ - progress_m_;
  const double scale = std::clamp(remaining / 0.5, 0.2, 1.0);
  w = std::clamp(w, -max_turn_rate_rad_s, max_turn_rate_rad_s);
  return {v * scale, w};
}

}  // namespace evermap::sim
