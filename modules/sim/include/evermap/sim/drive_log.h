// The proprioceptive and range sensors of a drive, logged at their periods
// as `evermap sim record` logs them: every odometry period the ground-truth
// pose (CObservationRobotPose, label GROUND_TRUTH) and the odometry, every
// sonar period the sonar ring, every laser period the laser (when enabled).
// Shared by the scripted drives (recorder.h) and the closed-loop navigation
// runs (eval), so both write the same standard rawlog content. Cameras are
// logged by their producers (the drive recorder's schedule, or
// SimPanoramaSource's capture callback) into the same sink.
#pragma once

#include <cstdint>
#include <random>

#include "evermap/core/time.h"
#include "evermap/sim/recorder.h"

namespace evermap::sim {

class Environment;

// A sensor that fires every period_s of simulated time (never if period 0).
class PeriodicSchedule {
 public:
  explicit PeriodicSchedule(double period_s) : period_s_(period_s) {}
  // True once per period, at the first call at or after the due time.
  bool Due(double t_s);

 private:
  double period_s_;
  double next_s_ = 0.0;
};

class DriveLog {
 public:
  // Periods from `options` (odometry_period_s, sonar_period_s,
  // laser_period_s). The noise of the range sensors is drawn from `rng`.
  // `rig`, `sink` and `rng` must outlive the log.
  DriveLog(const RigOptions& rig, const RecordOptions& options, ObservationSink& sink, std::mt19937_64& rng);

  // Logs what is due at the robot's current time; `t` is its wall-clock
  // stamp. Call once per simulation step, before the robot moves.
  void Sense(const SimRobot& robot, Environment& environment, Ticks t);
  // The resting pose at the end of a drive (ground truth and odometry).
  void Finish(const SimRobot& robot, Ticks t);

 private:
  const RigOptions& rig_;
  ObservationSink& sink_;
  std::mt19937_64& rng_;
  PeriodicSchedule odometry_, sonar_, laser_;
};

}  // namespace evermap::sim
