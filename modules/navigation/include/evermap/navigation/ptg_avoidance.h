// Reactive obstacle avoidance with MRPT's PTG-based navigator (issue 14,
// item 4b): mrpt::nav::CReactiveNavigationSystem, the TP-Space reactive
// navigator of Blanco, Gonzalez & Fernandez-Madrigal ("Extending obstacle
// avoidance methods through multiple parameter-space transformations",
// Autonomous Robots 2008), with the holonomic method chosen in the INI
// (CHolonomicND, CHolonomicFullEval or CHolonomicVFF), wrapped as a
// DriveStrategy.
//
// Each control step:
//  1. The target is placed target_distance_m ahead of the robot along the
//     desired heading, in the frame the robot interface reports (odometry):
//     target = pose + target_distance_m (cos heading, sin heading).
//  2. It is handed to the navigator with navigate(): an intermediary waypoint
//     (targetIsIntermediaryWaypoint), so the navigator never "arrives", never
//     slows down for it and never stops at it. MRPT 2.5.8 has no call that
//     moves the target of an ongoing navigation, and re-issuing navigate()
//     is what its waypoint navigator does itself; because the robot is
//     already NAVIGATING the call does not restart the navigation (no new
//     start event, no PTG re-initialisation), and it also resets the
//     navigator's "not approaching the target" alarm, which a target that
//     keeps its distance would otherwise trip.
//  3. The cruise speed is applied as the navigator's absolute speed limit
//     (min(goal.speed_mps, robotMax_V_mps); curvature is kept), then
//     navigationStep() senses (senseObstacles: sonar ring, laser), evaluates
//     every PTG with the holonomic method and commands the robot.
//
// What is reported (DriveStepReport):
//  - avoiding: the path the navigator chose heads away from the target:
//    the bearing (from the robot) of the chosen PTG path's point at the
//    target's distance differs from the target's bearing by more than
//    avoid_deviation_deg. Without obstacles the navigator takes the path
//    through the target (deviation ~0); it leaves it only because obstacles
//    make another path better, and backing up (bearing ~180 deg) counts too.
//    Also avoiding: no motion was found at all (the navigator stopped the
//    robot; event "blocked"). Avoiding ends once the deviation has stayed
//    at or below the threshold for avoid_release_s of robot time, so one
//    obstacle is one manoeuvre, not a flicker of them. A step that kept the
//    previous command (MRPT's "NOP" continuation) keeps the state.
//  - manoeuvre_started: avoiding now and not in the previous step (event
//    "swerve" or "blocked"); each start counts as one avoidance manoeuvre.
//  - failed: the navigator is in its error state or recorded an error (a
//    refused robot call, an exception); PtgAvoidance::last_error() says why.
//    The next Step() clears the error and navigates again.
//  - speed_mps 0: the navigation is cancelled and the robot stopped.
//
// MRPT's own logging is silenced (console output off, nothing kept) unless a
// Logger is given, which receives its warnings and errors; the navigator's
// log files (.reactivenavlog) are disabled and the PTGs' collision-grid
// cache files are never written (see ptg_avoidance.cpp).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/navigation/drive_strategy.h"

namespace evermap {
class Logger;
namespace config {
class IniFile;
}
}  // namespace evermap

namespace evermap::navigation {

// MRPT's holonomic methods (the class names MRPT 2.5.8 registers).
enum class HolonomicMethod { kND, kFullEval, kVFF };
const char* HolonomicMethodName(HolonomicMethod method);  // "CHolonomicND", ...

// The MRPT navigator's own INI sections, as MRPT's loadConfigFile reads them:
// section -> key -> value text.
using MrptSections = std::map<std::string, std::map<std::string, std::string>>;

struct PtgAvoidanceOptions {
  // [navigation_ptg]
  double target_distance_m = 1.0;  // how far ahead along the heading the target is
  HolonomicMethod holonomic_method = HolonomicMethod::kFullEval;
  // The robot's collision disk as the PTGs see it: a regular polygon with
  // robot_shape_vertices corners circumscribing a disk of robot_radius_m
  // (MRPT's diff-drive PTGs take a polygon, the holonomic PTGs a radius).
  double robot_radius_m = 0.30;
  int robot_shape_vertices = 12;
  // Deviation of the chosen path from the target's bearing above which a
  // step counts as avoiding, and how long it must stay below to end the
  // manoeuvre (see above). Radians; _deg in the INI.
  double avoid_deviation_rad = 0.2617993877991494;  // 15 deg
  double avoid_release_s = 2.0;

  // The MRPT sections: [CAbstractNavigator], [CWaypointsNavigator],
  // [CAbstractPTGBasedReactive], [CReactiveNavigationSystem],
  // [CPointCloudFilterByDistance], [CHolonomicND], [CHolonomicFullEval],
  // [CHolonomicVFF], [CMultiObjectiveMotionOptimizerBase],
  // [CMultiObjMotionOpt_Scalarization]. Defaults: DefaultMrptSections(), a
  // working configuration for the simulated Pioneer (0.26 m, 0.5 m/s, 1 rad/s).
  // Three keys belong to [navigation_ptg] and must not appear here:
  // holonomic_method, RobotModel_shape2D_xs/_ys, RobotModel_circular_shape_radius.
  MrptSections mrpt = DefaultMrptSections();

  static MrptSections DefaultMrptSections();
  static const std::vector<std::string>& MrptSectionNames();

  // Reads [navigation_ptg] strictly (OptionTable) and every MRPT section the
  // file has; a section present in the file replaces the built-in one
  // entirely, absent ones keep the defaults. Then validates as Validate()
  // does. ConfigError naming the file, [section], key and expectation, e.g.
  //   ini/navigation.ini [CHolonomicND] TOO_CLOSE_OBSTACLES: unknown key: MRPT
  //   does not read it in this configuration (did you mean "TOO_CLOSE_OBSTACLE"?)
  static PtgAvoidanceOptions FromIni(const config::IniFile& ini);

  // The [navigation_ptg] ranges, then the MRPT sections: every section must
  // be one MRPT's navigator reads, every key one MRPT reads for this
  // configuration (recorded while MRPT loads it into a throwaway navigator;
  // holonomic and filter sections that are not in use are loaded into their
  // own component), the evermap-owned keys absent, and MRPT's loader must
  // accept it (required keys, known class names, PTG parameters). The
  // message names "[section] key".
  std::optional<std::string> Validate() const;
};

class PtgAvoidance : public DriveStrategy {
 public:
  // Builds and initialises MRPT's navigator (computes the PTGs' collision
  // grids: can take a second). `robot` must outlive this object, and every
  // Step()/Halt() must be given the same robot. `log`, if given, receives
  // MRPT's warnings and errors and must outlive this object.
  // ConfigError if the options are invalid.
  PtgAvoidance(const PtgAvoidanceOptions& options, mrpt::nav::CRobot2NavInterface& robot,
               const Logger* log = nullptr);
  ~PtgAvoidance() override;
  PtgAvoidance(const PtgAvoidance&) = delete;
  PtgAvoidance& operator=(const PtgAvoidance&) = delete;

  DriveStepReport Step(mrpt::nav::CRobot2NavInterface& robot, const DriveGoal& goal) override;
  void Halt(mrpt::nav::CRobot2NavInterface& robot) override;
  std::string_view name() const override { return "ptg"; }

  // The navigator's last error ("" if none since the last successful step).
  const std::string& last_error() const;
  // The last step's deviation of the chosen path from the target's bearing
  // (radians, >= 0; 0 before the first step and when blocked).
  double last_deviation_rad() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evermap::navigation
