#include "sonar_sectors.h"

#include <algorithm>
#include <cmath>

namespace evermap::navigation::internal {

SectorRanges NearestBySector(const std::vector<Point2>& points, const PaperAvoidanceOptions& o) {
  SectorRanges s;
  for (const Point2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double range = std::hypot(p.x, p.y);
    const double bearing = std::atan2(p.y, p.x);
    const double a = std::abs(bearing);
    double& nearest = a <= o.front_half_angle_rad ? s.front_m
                      : a > o.side_half_angle_rad ? s.rear_m
                      : bearing > 0.0             ? s.left_m
                                                  : s.right_m;
    nearest = std::min(nearest, range);
  }
  return s;
}

bool FrontBlocked(const SectorRanges& s, const PaperAvoidanceOptions& o) { return s.front_m < o.front_clearance_m; }
bool RearBlocked(const SectorRanges& s, const PaperAvoidanceOptions& o) { return s.rear_m < o.rear_clearance_m; }
bool SideBlocked(const SectorRanges& s, int side, const PaperAvoidanceOptions& o) {
  return (side > 0 ? s.left_m : s.right_m) < o.side_clearance_m;
}

RuleChoice ChooseRule(const SectorRanges& s, double error_rad, const PaperAvoidanceOptions& o) {
  const int towards = error_rad >= 0.0 ? 1 : -1;
  if (std::abs(error_rad) > o.turn_threshold_rad) {
    if (!SideBlocked(s, towards, o)) return {Rule::kRotate, towards};
    if (!SideBlocked(s, -towards, o)) return {Rule::kTurnBlocked, towards};
    return {Rule::kBothBlocked, towards};
  }
  if (!FrontBlocked(s, o)) return {Rule::kForward, towards};
  // "the direction which has the most free space": the side whose nearest
  // obstacle is farther; a tie (e.g. both empty) goes to the side of e.
  const int freer = s.left_m > s.right_m ? 1 : s.right_m > s.left_m ? -1 : towards;
  return {Rule::kForwardBlocked, freer};
}

}  // namespace evermap::navigation::internal
