#include "evermap/navigation/paper_avoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <mrpt/core/Clock.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TTwist2D.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include "evermap/core/angles.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "sonar_sectors.h"

namespace evermap::navigation {
namespace {

using config::Range;
using O = PaperAvoidanceOptions;

// deg/s keys are not angle keys (those end in _deg), so scaled.
constexpr double kDeg = std::numbers::pi / 180.0;

const config::OptionTable<O>& Table() {
  static const config::OptionTable<O> table = {
      config::Number("heading_gain", &O::heading_gain, Range::OpenClosed(0, 20)),
      config::Scaled("max_turn_rate_deg_s", "max_turn_rate_rad_s", &O::max_turn_rate_rad_s,
                     Range::OpenClosed(0, 720), kDeg),
      config::Angle("turn_threshold_deg", &O::turn_threshold_rad, Range::Open(0, 180)),
      config::Angle("front_half_angle_deg", &O::front_half_angle_rad, Range::Open(0, 90)),
      config::Angle("side_half_angle_deg", &O::side_half_angle_rad, Range::Open(0, 180)),
      config::Number("front_clearance_m", &O::front_clearance_m, Range::OpenClosed(0, 5)),
      config::Number("side_clearance_m", &O::side_clearance_m, Range::OpenClosed(0, 5)),
      config::Number("rear_clearance_m", &O::rear_clearance_m, Range::OpenClosed(0, 5)),
      config::Angle("escape_turn_deg", &O::escape_turn_rad, Range::OpenClosed(0, 90)),
      config::Number("escape_forward_m", &O::escape_forward_m, Range::Closed(0, 1)),
      config::Number("back_up_m", &O::back_up_m, Range::OpenClosed(0, 1)),
      config::Angle("free_turn_deg", &O::free_turn_rad, Range::OpenClosed(0, 90)),
      config::Number("free_forward_m", &O::free_forward_m, Range::Closed(0, 1)),
      config::Integer("max_recursion", &O::max_recursion, Range::Closed(1, 100)),
      config::Number("manoeuvre_speed_mps", &O::manoeuvre_speed_mps, Range::OpenClosed(0, 2)),
      config::Scaled("manoeuvre_turn_rate_deg_s", "manoeuvre_turn_rate_rad_s", &O::manoeuvre_turn_rate_rad_s,
                     Range::OpenClosed(0, 720), kDeg),
      config::Number("manoeuvre_gain", &O::manoeuvre_gain, Range::OpenClosed(0, 50)),
      config::Angle("turn_tolerance_deg", &O::turn_tolerance_rad, Range::OpenClosed(0, 5)),
      config::Number("move_tolerance_m", &O::move_tolerance_m, Range::OpenClosed(0, 0.05)),
      config::Number("manoeuvre_timeout_s", &O::manoeuvre_timeout_s, Range::OpenClosed(0, 600)),
  };
  return table;
}

// A leg's command magnitude: full rate, slowing to a tenth of it near the
// end, never more than what would cover the remainder in one control
// interval (dt_s = 0: unknown, no limit).
double LegRate(double max_rate, double gain, double remaining, double dt_s) {
  double rate = std::min(max_rate, std::max(0.1 * max_rate, gain * remaining));
  if (dt_s > 0.0) rate = std::min(rate, remaining / dt_s);
  return rate;
}

}  // namespace

PaperAvoidanceOptions PaperAvoidanceOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, Table());
}

std::optional<std::string> PaperAvoidanceOptions::Validate() const {
  return config::ValidateOptions(*this, Table())
      .Check(front_half_angle_rad < side_half_angle_rad, "side_half_angle_rad", side_half_angle_rad,
             "must be > front_half_angle_rad")
      .Error();
}

PaperAvoidance::PaperAvoidance(PaperAvoidanceOptions options) : options_(options) {
  config::ThrowIfInvalid(options_, "paper avoidance options");
}

void PaperAvoidance::Forget() {
  legs_.clear();
  leg_started_ = false;
  wait_after_ = false;
  recursion_turns_ = 0;
  waiting_since_s_.reset();
}

bool PaperAvoidance::Command(mrpt::nav::CRobot2NavInterface& robot, double v_mps, double w_rad_s) {
  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = v_mps;
  cmd.ang_vel = w_rad_s;
  return robot.changeSpeeds(cmd);
}

bool PaperAvoidance::Stop(mrpt::nav::CRobot2NavInterface& robot) { return robot.stop(false); }

DriveStepReport PaperAvoidance::Fail(mrpt::nav::CRobot2NavInterface& robot) {
  Forget();
  Stop(robot);  // best effort: the interface already refused a call
  DriveStepReport report;
  report.failed = true;
  return report;
}

void PaperAvoidance::Halt(mrpt::nav::CRobot2NavInterface& robot) {
  Forget();
  Stop(robot);
}

void PaperAvoidance::Start(const char* event, std::deque<Leg> legs, bool wait_after, int side) {
  last_event_ = event;
  legs_ = std::move(legs);
  leg_started_ = false;
  wait_after_ = wait_after;
  side_ = side;
  recursion_turns_ = 0;
  waiting_since_s_.reset();
}

bool PaperAvoidance::Continue(mrpt::nav::CRobot2NavInterface& robot, const Pose& pose,
                              const internal::SectorRanges& sectors, DriveStepReport& report, bool& running) {
  const O& o = options_;
  while (!legs_.empty()) {
    Leg& leg = legs_.front();
    if (leg.kind == Leg::Kind::kRecheckFront) {
      // The paper's recursion: turn again while the front stays blocked.
      legs_.pop_front();
      if (!internal::FrontBlocked(sectors, o)) {
        if (o.free_forward_m > 0.0) legs_.push_back({Leg::Kind::kMove, o.free_forward_m});
      } else if (recursion_turns_ < o.max_recursion) {
        ++recursion_turns_;
        legs_.push_back({Leg::Kind::kTurn, side_ * o.free_turn_rad});
        legs_.push_back({Leg::Kind::kRecheckFront, 0.0});
      } else {
        last_event_ = "boxed_in";
        report.event = last_event_;
        legs_.clear();
        wait_after_ = true;
      }
      continue;
    }
    if (!leg_started_) {
      leg_started_ = true;
      leg_start_ = pose;
      leg_start_s_ = now_s_;
    }
    const bool timed_out = now_s_ - leg_start_s_ > o.manoeuvre_timeout_s;
    const double sign = leg.amount >= 0.0 ? 1.0 : -1.0;
    if (leg.kind == Leg::Kind::kTurn) {
      const double turned = sign * WrapToPi(pose.yaw - leg_start_.yaw);
      const double remaining = std::abs(leg.amount) - turned;
      if (!timed_out && remaining > o.turn_tolerance_rad) {
        const double w = LegRate(o.manoeuvre_turn_rate_rad_s, o.manoeuvre_gain, remaining, dt_s_);
        return Command(robot, 0.0, sign * w);
      }
    } else {
      const double moved = std::hypot(pose.x - leg_start_.x, pose.y - leg_start_.y);
      const double remaining = std::abs(leg.amount) - moved;
      // A leg never drives into a sector that has become blocked.
      const bool blocked = sign > 0 ? internal::FrontBlocked(sectors, o) : internal::RearBlocked(sectors, o);
      if (!timed_out && !blocked && remaining > o.move_tolerance_m) {
        const double v = LegRate(o.manoeuvre_speed_mps, o.manoeuvre_gain, remaining, dt_s_);
        return Command(robot, sign * v, 0.0);
      }
    }
    legs_.pop_front();
    leg_started_ = false;
  }
  running = false;
  if (wait_after_) {
    wait_after_ = false;
    waiting_since_s_ = now_s_;
  }
  return true;
}

DriveStepReport PaperAvoidance::Step(mrpt::nav::CRobot2NavInterface& robot, const DriveGoal& goal) {
  const O& o = options_;
  DriveStepReport report;

  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp stamp;
  std::string frame;
  if (!robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame)) return Fail(robot);
  now_s_ = mrpt::Clock::toDouble(stamp);
  dt_s_ = last_now_s_ && now_s_ > *last_now_s_ ? now_s_ - *last_now_s_ : 0.0;
  last_now_s_ = now_s_;
  // The goal's heading is in the odometry frame, so is everything here.
  const Pose here{odometry.x, odometry.y, odometry.phi};

  mrpt::maps::CSimplePointsMap obstacles;
  mrpt::system::TTimeStamp obstacles_stamp;
  if (!robot.senseObstacles(obstacles, obstacles_stamp)) return Fail(robot);
  std::vector<internal::Point2> points(obstacles.size());
  for (size_t i = 0; i < points.size(); ++i) {
    float x = 0, y = 0;
    obstacles.getPoint(i, x, y);
    points[i] = {x, y};
  }
  const internal::SectorRanges sectors = internal::NearestBySector(points, o);

  if (goal.speed_mps <= 0.0) {
    Forget();
    if (!Stop(robot)) return Fail(robot);
    return report;
  }

  if (!legs_.empty()) {
    bool running = true;
    if (!Continue(robot, here, sectors, report, running)) return Fail(robot);
    if (running) {
      report.avoiding = true;
      return report;
    }
  }
  if (waiting_since_s_) {
    if (goal.heading_stamp_s <= *waiting_since_s_) {
      report.waiting_for_heading = true;
      if (!Stop(robot)) return Fail(robot);
      return report;
    }
    waiting_since_s_.reset();
  }

  const double error = WrapToPi(goal.heading_rad - here.yaw);
  const internal::RuleChoice choice = internal::ChooseRule(sectors, error, o);
  const double w = std::clamp(o.heading_gain * error, -o.max_turn_rate_rad_s, o.max_turn_rate_rad_s);
  switch (choice.rule) {
    case internal::Rule::kForward: {
      const double v = goal.speed_mps * (1.0 - 0.5 * std::abs(error) / o.turn_threshold_rad);
      if (!Command(robot, v, w)) return Fail(robot);
      return report;
    }
    case internal::Rule::kRotate:
      if (!Command(robot, 0.0, w)) return Fail(robot);
      return report;
    case internal::Rule::kTurnBlocked:
      Start("turn_blocked",
            {{Leg::Kind::kTurn, -choice.side * o.escape_turn_rad}, {Leg::Kind::kMove, o.escape_forward_m}},
            true, -choice.side);
      break;
    case internal::Rule::kBothBlocked:
      Start("both_blocked", {{Leg::Kind::kMove, -o.back_up_m}}, true, choice.side);
      break;
    case internal::Rule::kForwardBlocked:
      Start("forward_blocked", {{Leg::Kind::kTurn, choice.side * o.free_turn_rad}, {Leg::Kind::kRecheckFront, 0.0}},
            false, choice.side);
      recursion_turns_ = 1;
      break;
  }
  report.manoeuvre_started = true;
  report.event = last_event_;
  bool running = true;
  if (!Continue(robot, here, sectors, report, running)) return Fail(robot);
  report.avoiding = running;
  if (!running) {
    // Ended at once (e.g. every leg was cut by a blocked sector).
    report.waiting_for_heading = waiting_since_s_.has_value();
    if (!Stop(robot)) return Fail(robot);
  }
  return report;
}

}  // namespace evermap::navigation
