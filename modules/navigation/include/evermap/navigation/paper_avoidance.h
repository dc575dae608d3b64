// The paper's reactive sonar obstacle avoidance as a DriveStrategy (Dayoub
// et al., §6: "When the robot receives a command to rotate, it checks its
// sonar range readings first. If the sonar ranges allow for movement, the
// robot simply executes the movement; otherwise, it turns 10° in the opposite
// direction and then moves forward for a distance of 50 mm. After that it
// re-estimates the desired heading using the view from its new position. If
// both directions are blocked, the robot moves backward 100 mm and then
// re-estimates the desired heading from its new position. Finally, if the
// robot receives a command to move forward but there is no room for the
// movement based on sonar readings, the robot checks the sonar ranges on its
// right and left sides and then turns in the direction which has the most
// free space. This procedure is done in a recursive manner.")
//
// Each Step():
//  1. reads the odometry pose (the `odometry` output of getCurrentPoseAndSpeeds,
//     the frame of DriveGoal::heading_rad) and its timestamp ("now",
//     mrpt::Clock::toDouble), and the obstacle points (senseObstacles: robot
//     frame, x forward, y left);
//  2. splits the points by bearing b = atan2(y, x) into sectors and keeps the
//     nearest range per sector, measured from the ROBOT CENTRE:
//       front |b| <= front_half_angle, left front_half < b <= side_half,
//       right -side_half <= b < -front_half, rear |b| > side_half;
//     a sector is blocked when that nearest range is below its clearance
//     (front_clearance_m, side_clearance_m, rear_clearance_m);
//  3. continues a manoeuvre in progress (below), or holds still after one
//     until the goal's heading is newer than the manoeuvre's end; otherwise
//  4. applies the rule to the heading error e = wrap(goal.heading - yaw):
//     - |e| > turn_threshold is "a command to rotate" towards sign(e):
//         the side it turns to is free   -> rotate in place, w = clamp(gain e)
//                                           (a disk robot cannot hit anything
//                                           turning in place; the check is on
//                                           where it is about to drive);
//         that side blocked, other free  -> "turn_blocked": turn escape_turn
//                                           the other way, move escape_forward,
//                                           then wait for a fresh heading;
//         both sides blocked             -> "both_blocked": back up back_up_m,
//                                           then wait for a fresh heading;
//     - otherwise "a command to move forward":
//         front free    -> v = speed (1 - 0.5 |e| / turn_threshold), w = clamp(gain e);
//         front blocked -> "forward_blocked": turn free_turn towards the side
//                          whose nearest obstacle is farther (a tie goes to
//                          the side of e, then left), re-check the front and
//                          turn again the same way while it stays blocked (the
//                          paper's recursion; the side is kept so the robot does
//                          not dither), then move free_forward_m and drive on.
//                          After max_recursion turns without room the robot is
//                          boxed in: it stops (event "boxed_in") and waits for
//                          a fresh heading, then the rules start over.
//     goal.speed_mps <= 0 stops the robot and forgets any manoeuvre.
//
// Report: manoeuvre_started and event in the step a manoeuvre begins
// ("boxed_in" is reported as an event of the step it happens in, without
// manoeuvre_started); avoiding while its legs run; waiting_for_heading (with
// avoiding false) while holding still for a fresh heading after it.
//
// Manoeuvre legs are closed on odometry: a turn ends when the yaw has changed
// by the angle (within turn_tolerance), a move when the odometry position is
// the distance away from where the leg began (within move_tolerance). Near the
// end the command slows down, rate = min(max rate, max(0.1 max rate,
// manoeuvre_gain * remaining), remaining / last control interval), so a robot
// that follows its commands does not overshoot. A forward leg ends early when
// the front becomes blocked, a backward leg when the rear does; any leg ends
// after manoeuvre_timeout_s (a robot that does not move). Speeds of legs are
// manoeuvre_speed_mps and manoeuvre_turn_rate_deg_s.
//
// Departures from the paper, all documented above: the free_forward_m move
// after the forward-blocked turns (the paper gives none; without it the next
// rotate command turns the robot straight back to the obstacle), the fixed
// side during the recursion, the boxed-in stop, and the early end of legs that
// would drive into a blocked sector.
//
// Commands: mrpt::kinematics::CVehicleVelCmd_DiffDriven through changeSpeeds;
// a stop is stop(false). A call the interface refuses (returns false) gives a
// report with failed = true; the manoeuvre is forgotten and a stop attempted.
//
// Options: INI section [navigation_paper_avoidance] (see ini/navigation.ini),
// read strictly by PaperAvoidanceOptions::FromConfig.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "evermap/navigation/drive_strategy.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::navigation {

namespace internal {
struct SectorRanges;  // sonar_sectors.h (private)
}

struct PaperAvoidanceOptions {
  // Normal driving. INI: heading_gain, max_turn_rate_deg_s, turn_threshold_deg.
  double heading_gain = 1.5;  // w = heading_gain * e  [1/s]
  double max_turn_rate_rad_s = 0.7853981633974483;  // 45 deg/s, clamps w
  double turn_threshold_rad = 0.3490658503988659;   // 20 deg: above, a command to rotate
  // Sectors (bearing in the robot frame) and clearances (from the robot centre).
  double front_half_angle_rad = 0.6981317007977318;  // 40 deg: the +-10 and +-30 deg sonars
  double side_half_angle_rad = 1.7453292519943295;   // 100 deg: the +-50 and +-90 deg sonars
  double front_clearance_m = 0.55;  // 0.26 m robot radius + 0.29 m
  double side_clearance_m = 0.45;
  double rear_clearance_m = 0.40;
  // The paper's manoeuvres.
  double escape_turn_rad = 0.17453292519943295;  // 10 deg (paper)
  double escape_forward_m = 0.05;                // 50 mm (paper)
  double back_up_m = 0.10;                       // 100 mm (paper)
  double free_turn_rad = 0.5235987755982988;     // 30 deg per forward-blocked turn
  double free_forward_m = 0.05;                  // move once the front is free
  int max_recursion = 12;  // forward-blocked turns before "boxed in" (12 x 30 deg = a full turn)
  // How legs are driven.
  double manoeuvre_speed_mps = 0.10;
  double manoeuvre_turn_rate_rad_s = 0.5235987755982988;  // 30 deg/s
  double manoeuvre_gain = 2.0;                            // slow-down near a leg's end [1/s]
  double turn_tolerance_rad = 0.008726646259971648;       // 0.5 deg
  double move_tolerance_m = 0.002;
  double manoeuvre_timeout_s = 10.0;  // per leg

  static PaperAvoidanceOptions FromConfig(const config::IniSection& section);
  // Every key's range, and: front_half_angle < side_half_angle.
  std::optional<std::string> Validate() const;
};

class PaperAvoidance : public DriveStrategy {
 public:
  // ConfigError if `options` are invalid.
  explicit PaperAvoidance(PaperAvoidanceOptions options = {});

  DriveStepReport Step(mrpt::nav::CRobot2NavInterface& robot, const DriveGoal& goal) override;
  void Halt(mrpt::nav::CRobot2NavInterface& robot) override;
  std::string_view name() const override { return "paper"; }

  // The last manoeuvre event that began ("turn_blocked", "both_blocked",
  // "forward_blocked", "boxed_in"), "" before any.
  const char* last_event() const { return last_event_; }
  const PaperAvoidanceOptions& options() const { return options_; }

 private:
  // One leg of a manoeuvre, measured on odometry: a turn by `amount` rad
  // (signed, counter-clockwise positive), a move by `amount` m (negative =
  // backward), or the forward-blocked re-check of the front.
  struct Leg {
    enum class Kind { kTurn, kMove, kRecheckFront } kind = Kind::kTurn;
    double amount = 0.0;
  };
  struct Pose {
    double x = 0.0, y = 0.0, yaw = 0.0;
  };
  DriveStepReport Fail(mrpt::nav::CRobot2NavInterface& robot);
  void Forget();
  void Start(const char* event, std::deque<Leg> legs, bool wait_after, int side);
  // Runs the manoeuvre's legs from `pose`; false when a command was refused.
  // Sets `running` to false when the last leg has ended.
  bool Continue(mrpt::nav::CRobot2NavInterface& robot, const Pose& pose, const internal::SectorRanges& sectors,
                DriveStepReport& report, bool& running);
  bool Command(mrpt::nav::CRobot2NavInterface& robot, double v_mps, double w_rad_s);
  bool Stop(mrpt::nav::CRobot2NavInterface& robot);

  PaperAvoidanceOptions options_;
  const char* last_event_ = "";
  // Control time: the pose's timestamp; dt_s_ the last interval (0 = unknown).
  std::optional<double> last_now_s_;
  double now_s_ = 0.0;
  double dt_s_ = 0.0;
  // The manoeuvre in progress (legs non-empty) and its current leg's start.
  std::deque<Leg> legs_;
  bool leg_started_ = false;
  Pose leg_start_;
  double leg_start_s_ = 0.0;
  bool wait_after_ = false;
  int side_ = 1;             // +1 left, -1 right: the forward-blocked turn direction
  int recursion_turns_ = 0;  // forward-blocked turns made so far
  // Holding still for a heading newer than this (seconds, robot clock).
  std::optional<double> waiting_since_s_;
};

}  // namespace evermap::navigation
