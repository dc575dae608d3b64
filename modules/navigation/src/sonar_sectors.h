// The pure half of the paper's avoidance (paper_avoidance.h): obstacle
// points in the robot frame -> the nearest range per sector, and the rule
// that says what a heading error calls for. No robot, no state, no MRPT.
#pragma once

#include <limits>
#include <vector>

#include "evermap/navigation/paper_avoidance.h"

namespace evermap::navigation::internal {

struct Point2 {
  double x = 0.0, y = 0.0;  // robot frame: x forward, y left (m)
};

// Nearest obstacle distance from the robot centre per sector (+inf: none).
struct SectorRanges {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double front_m = kNone;
  double left_m = kNone;
  double right_m = kNone;
  double rear_m = kNone;
};

// Sectors by bearing b = atan2(y, x) (paper_avoidance.h, step 2); the bounds
// belong to the inner sector. Non-finite points are ignored.
SectorRanges NearestBySector(const std::vector<Point2>& points, const PaperAvoidanceOptions& options);

bool FrontBlocked(const SectorRanges& s, const PaperAvoidanceOptions& o);
bool RearBlocked(const SectorRanges& s, const PaperAvoidanceOptions& o);
// side: +1 left, -1 right.
bool SideBlocked(const SectorRanges& s, int side, const PaperAvoidanceOptions& o);

enum class Rule {
  kForward,         // drive on with w = gain e
  kRotate,          // rotate in place towards `side`
  kTurnBlocked,     // wanted to turn towards `side`, which is blocked
  kBothBlocked,     // wanted to turn, both sides blocked
  kForwardBlocked,  // front blocked: turn towards `side`, the freer one
};

struct RuleChoice {
  Rule rule = Rule::kForward;
  int side = 1;  // +1 left, -1 right (see Rule)
};

// The paper's rule for heading error `error_rad` (wrapped) and the sectors.
RuleChoice ChooseRule(const SectorRanges& s, double error_rad, const PaperAvoidanceOptions& o);

}  // namespace evermap::navigation::internal
