#include "evermap/sim/drive_log.h"

#include <algorithm>
#include <cmath>

#include "evermap/sim/environment.h"
#include "evermap/sim/range_sensors.h"
#include "observation_builder.h"

namespace evermap::sim {

bool PeriodicSchedule::Due(double t_s) {
  if (period_s_ <= 0 || t_s + 1e-9 < next_s_) return false;
  next_s_ += period_s_ * std::max(1.0, std::floor((t_s - next_s_) / period_s_ + 1.0));
  return true;
}

DriveLog::DriveLog(const RigOptions& rig, const RecordOptions& options, ObservationSink& sink,
                   std::mt19937_64& rng)
    : rig_(rig),
      sink_(sink),
      rng_(rng),
      odometry_(options.odometry_period_s),
      sonar_(options.sonar_period_s),
      laser_(rig.laser.enabled ? options.laser_period_s : 0.0) {}

void DriveLog::Sense(const SimRobot& robot, Environment& environment, Ticks t) {
  const double t_s = robot.time_s();
  const Pose2 pose = robot.true_pose();
  if (odometry_.Due(t_s)) {
    sink_.Add(*detail::MakeGroundTruth(pose, t));
    sink_.Add(*detail::MakeOdometry(robot.odometry_pose(), robot.speed_mps(), robot.turn_rate_rad_s(), t,
                                    rig_.odometry.label));
  }
  const bool want_sonar = sonar_.Due(t_s), want_laser = laser_.Due(t_s);
  if (!want_sonar && !want_laser) return;
  const Renderer& renderer = environment.RendererAt(t);
  if (want_sonar) sink_.Add(*detail::MakeSonar(SenseSonar(renderer, pose, rig_.sonar, rng_), t, rig_.sonar));
  if (want_laser) sink_.Add(*detail::MakeLaser(SenseLaser(renderer, pose, rig_.laser, rng_), t, rig_.laser));
}

void DriveLog::Finish(const SimRobot& robot, Ticks t) {
  sink_.Add(*detail::MakeGroundTruth(robot.true_pose(), t));
  sink_.Add(*detail::MakeOdometry(robot.odometry_pose(), 0.0, 0.0, t, rig_.odometry.label));
}

}  // namespace evermap::sim
