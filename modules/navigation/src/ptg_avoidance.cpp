#include "evermap/navigation/ptg_avoidance.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include <mrpt/nav/reactive/CLogFileRecord.h>
#include <mrpt/nav/reactive/CReactiveNavigationSystem.h>
#include <mrpt/nav/tpspace/CParameterizedTrajectoryGenerator.h>

#include "evermap/core/angles.h"
#include "evermap/core/logging.h"
#include "evermap/core/options.h"
#include "ptg_navigator_config.h"
#include "robot_link.h"

namespace evermap::navigation {
namespace {

// MRPT's navigator with its delay-measuring time logger kept quiet (it is
// protected, and prints its statistics on destruction).
class Navigator : public mrpt::nav::CReactiveNavigationSystem {
 public:
  explicit Navigator(mrpt::nav::CRobot2NavInterface& robot) : CReactiveNavigationSystem(robot, false, false, "") {
    m_timlog_delays.logging_enable_console_output = false;
    m_timlog_delays.setMinLoggingLevel(mrpt::system::LVL_ERROR);
  }
};

// MRPT's messages at or above `level` go to `log` (nothing else is printed).
void RouteLogging(mrpt::system::COutputLogger& logger, const Logger* log) {
  logger.logging_enable_console_output = false;
  logger.logging_enable_keep_record = false;
  logger.setMinLoggingLevel(log ? mrpt::system::LVL_WARN : mrpt::system::LVL_ERROR);
  if (!log) return;
  logger.logRegisterCallback([log](std::string_view msg, const mrpt::system::VerbosityLevel level,
                                   std::string_view, const mrpt::Clock::time_point) {
    std::string text = "MRPT navigator: " + std::string(msg);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    log->Log(level >= mrpt::system::LVL_ERROR ? LogLevel::kError : LogLevel::kWarn, text);
  });
}

// What the navigator chose in its last step, from its log record.
struct Choice {
  bool blocked = false;  // no motion found: the robot was stopped
  // Bearing of the chosen path's point at the target's distance minus the
  // target's bearing, both from the robot (|.|, radians); nullopt when the
  // step continued the previous command or the record does not tell.
  std::optional<double> deviation_rad;
};

Choice ReadChoice(Navigator& nav, const mrpt::nav::CLogFileRecord& rec) {
  Choice c;
  const int n_ptgs = static_cast<int>(nav.getPTG_count());
  // Index n_ptgs is MRPT's "NOP": keep executing the last command (the
  // record then has no command of its own). It needs an unchanged target,
  // i.e. a robot that did not move since the last step.
  if (rec.nSelectedPTG == n_ptgs) return c;
  if (rec.nSelectedPTG < 0 || !rec.cmd_vel || rec.cmd_vel->isStopCmd()) {
    c.blocked = true;
    return c;
  }
  if (rec.nSelectedPTG > n_ptgs || rec.nSelectedPTG >= static_cast<int>(rec.infoPerPTG.size()) ||
      rec.WS_targets_relative.empty()) {
    return c;
  }
  const mrpt::nav::CParameterizedTrajectoryGenerator* ptg = nav.getPTG(static_cast<size_t>(rec.nSelectedPTG));
  const uint16_t k = ptg->alpha2index(rec.infoPerPTG[rec.nSelectedPTG].desiredDirection);
  const mrpt::math::TPose2D& target = rec.WS_targets_relative.front();
  const double target_bearing = std::atan2(target.y, target.x);
  uint32_t step = 0;
  ptg->getPathStepForDist(k, std::min(std::hypot(target.x, target.y), ptg->getRefDistance()), step);
  const mrpt::math::TPose2D p = ptg->getPathPose(k, step);
  // A path that has only turned on the spot so far points where it faces.
  const double path_bearing = std::hypot(p.x, p.y) > 1e-3 ? std::atan2(p.y, p.x) : p.phi;
  c.deviation_rad = std::abs(WrapToPi(path_bearing - target_bearing));
  return c;
}

}  // namespace

struct PtgAvoidance::Impl {
  Impl(const PtgAvoidanceOptions& o, mrpt::nav::CRobot2NavInterface& r)
      : options(o), robot(r), link(&r), navigator(link) {}

  PtgAvoidanceOptions options;
  mrpt::nav::CRobot2NavInterface& robot;
  internal::RobotLink link;  // declared before the navigator, which uses it until destroyed
  Navigator navigator;
  double max_speed_mps = 0.0;  // robotMax_V_mps as configured
  bool avoiding = false;
  std::string last_error;
  double last_deviation_rad = 0.0;
  std::optional<double> calm_since_s;  // robot time since the deviation is small
  mrpt::nav::CLogFileRecord record;
};

PtgAvoidance::PtgAvoidance(const PtgAvoidanceOptions& options, mrpt::nav::CRobot2NavInterface& robot,
                           const Logger* log) {
  config::ThrowIfInvalid(options, "PTG avoidance options");
  impl_ = std::make_unique<Impl>(options, robot);
  Navigator& nav = impl_->navigator;
  RouteLogging(nav, log);
  // No .reactivenavlog files (the constructor's enableLogToFile = false);
  // the step's record is kept in memory for the report instead.
  nav.enableLogFile(false);
  nav.enableKeepLogRecords(true);
  // MRPT caches each PTG's collision grid as "<dir>/ReacNavGrid_NNN.dat.gz",
  // loaded if present and written otherwise. A directory below /dev/null can
  // never exist, so the load fails, the grid is computed in memory and the
  // write fails quietly (MRPT catches it): nothing touches the disk.
  nav.params_abstract_ptg_navigator.ptg_cache_files_directory = "/dev/null";
  mrpt::config::CConfigFileMemory config;
  internal::FillMrptConfig(options, config);
  nav.loadConfigFile(config);
  nav.initialize();
  impl_->max_speed_mps = nav.getCurrentRobotSpeedLimits().robotMax_V_mps;
}

PtgAvoidance::~PtgAvoidance() = default;

const std::string& PtgAvoidance::last_error() const { return impl_->last_error; }
double PtgAvoidance::last_deviation_rad() const { return impl_->last_deviation_rad; }

void PtgAvoidance::Halt(mrpt::nav::CRobot2NavInterface& robot) {
  if (&robot != &impl_->robot) throw std::logic_error("PtgAvoidance::Halt: not the robot it was built for");
  impl_->navigator.cancel();  // also stops the robot
  robot.stop(false);
  impl_->avoiding = false;
  impl_->calm_since_s.reset();
}

DriveStepReport PtgAvoidance::Step(mrpt::nav::CRobot2NavInterface& robot, const DriveGoal& goal) {
  if (&robot != &impl_->robot) throw std::logic_error("PtgAvoidance::Step: not the robot it was built for");
  Impl& m = *impl_;
  Navigator& nav = m.navigator;
  DriveStepReport report;
  m.last_error.clear();
  if (!(goal.speed_mps > 0.0)) {
    Halt(robot);
    return report;
  }
  if (nav.getCurrentState() == Navigator::NAV_ERROR) nav.resetNavError();

  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp stamp;
  std::string frame_id = "map";
  if (!robot.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame_id)) {
    m.last_error = "the robot did not report its pose";
    report.failed = true;
    report.event = "robot_error";
    return report;
  }

  Navigator::TNavigationParams params;
  params.target.target_coords =
      mrpt::math::TPose2D(pose.x + m.options.target_distance_m * std::cos(goal.heading_rad),
                          pose.y + m.options.target_distance_m * std::sin(goal.heading_rad), goal.heading_rad);
  params.target.target_frame_id = frame_id;
  params.target.targetAllowedDistance = 0.1f;
  params.target.targetIsRelative = false;
  params.target.targetIsIntermediaryWaypoint = true;  // never arrive, never slow down for it
  // A relative speed >= 0.11 turns the holonomic methods' slow-down near
  // the target off (CAbstractPTGBasedReactive::build_movement_candidate),
  // which a target that is never reached needs. Except for VFF: MRPT 2.5.8's
  // CHolonomicVFF::navigate sets its output speed only inside its slow-down
  // branch (else 0: the robot never moves), so it gets the slow-down, which
  // for a target target_distance_m away never slows anything.
  params.target.targetDesiredRelSpeed = m.options.holonomic_method == HolonomicMethod::kVFF ? 0.1 : 1.0;
  nav.changeCurrentRobotSpeedLimits().robotMax_V_mps = std::min(goal.speed_mps, m.max_speed_mps);
  nav.navigate(&params);
  nav.navigationStep();

  // MRPT restores the NAVIGATING state after an exception inside a step
  // (CAbstractNavigator::performNavigationStepNavigating), so the error
  // reason is the reliable sign.
  const auto reason = nav.getErrorReason();
  if (nav.getCurrentState() == Navigator::NAV_ERROR || reason.error_code != mrpt::nav::CAbstractNavigator::ERR_NONE) {
    m.last_error = reason.error_msg.empty() ? "navigator error" : reason.error_msg;
    report.failed = true;
    report.event = "navigator_error";
    m.avoiding = false;
    m.calm_since_s.reset();
    return report;
  }

  nav.getLastLogRecord(m.record);
  const double t_s = mrpt::Clock::toDouble(stamp);
  const Choice choice = ReadChoice(nav, m.record);
  bool avoiding = m.avoiding;
  const char* event = "swerve";
  if (choice.blocked) {
    avoiding = true;  // no collision-free motion: the navigator stopped the robot
    event = "blocked";
    m.last_deviation_rad = 0.0;
    m.calm_since_s.reset();
  } else if (choice.deviation_rad) {
    m.last_deviation_rad = *choice.deviation_rad;
    if (m.last_deviation_rad > m.options.avoid_deviation_rad) {
      avoiding = true;
      m.calm_since_s.reset();
    } else {
      if (!m.calm_since_s) m.calm_since_s = t_s;
      if (t_s - *m.calm_since_s >= m.options.avoid_release_s) avoiding = false;
    }
  }  // else: the previous command continues (NOP): the state stays as it was
  report.manoeuvre_started = avoiding && !m.avoiding;
  report.avoiding = avoiding;
  if (report.manoeuvre_started) report.event = event;
  m.avoiding = avoiding;
  return report;
}

}  // namespace evermap::navigation
