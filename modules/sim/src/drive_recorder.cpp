// Teach and route recordings: the robot drives the route loop on MRPT's
// simulated clock, and each sensor fires on its own period.
#include <cmath>
#include <numbers>
#include <random>

#include "environment_sensors.h"
#include "evermap/core/error.h"
#include "evermap/sim/drive_log.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/range_sensors.h"
#include "evermap/sim/route_follower.h"
#include "observation_builder.h"
#include "record_internal.h"

namespace evermap::sim::detail {

void RecordDrives(const World& world, const RigOptions& rig, const RecordOptions& options,
                  const RecordRequest& request, CountingSink& sink, RecordSummary& summary,
                  const std::function<void(double)>& progress) {
  std::vector<Eigen::Vector2d> loop;
  for (const RouteNode& node : world.route()) loop.push_back(node.xy);
  const bool teach = request.scenario == Scenario::kTeach;
  const double speed = teach ? options.teach_speed_mps : options.route_speed_mps;

  for (int day = 0; day < request.days; ++day) {
    const Ticks t0 = request.start + day * kTicksPerDay;
    const std::uint64_t run_seed = MixSeed(options.seed, teach ? 1 : 2, static_cast<std::uint64_t>(day));
    RouteFollower follower(loop, options.lookahead_m);
    SimRobot robot(rig.robot, rig.odometry, follower.StartPose(), run_seed);
    Environment env(world, rig.robot.height_m);
    std::mt19937_64 sensor_rng(MixSeed(run_seed, 3));
    DriveLog log(rig, options, sink, sensor_rng);
    PeriodicSchedule panorama(options.panorama_period_s), rgbd(options.rgbd_period_s);
    // The operator's imperfect line: a slow sideways sway with a per-run phase.
    const double phase = std::uniform_real_distribution<double>(0, 2 * std::numbers::pi)(sensor_rng);

    while (!follower.done()) {
      const double t_s = robot.time_s();
      if (t_s > options.max_run_s) {
        throw DataError("sim record: the drive of day " + std::to_string(day + 1) +
                        " did not close the route loop within max_run_s = " +
                        std::to_string(options.max_run_s) + " s (progress " +
                        std::to_string(follower.progress_m()) + " of " + std::to_string(follower.length_m()) +
                        " m)");
      }
      const Ticks t = t0 + SecondsToTicks(t_s);
      const Pose2 pose = robot.true_pose();
      log.Sense(robot, env, t);
      const bool want_pano = panorama.Due(t_s), want_rgbd = rgbd.Due(t_s);
      if (want_pano || want_rgbd) {
        const Renderer& renderer = env.RendererAt(t);
        if (want_pano) sink.Add(*RenderPanoramaObservation(renderer, pose, t, rig.panorama));
        if (want_rgbd) sink.Add(*RenderRgbdObservation(renderer, pose, t, rig.rgbd, sensor_rng));
      }

      const double wobble =
          teach ? options.teach_wobble_m * std::sin(2 * std::numbers::pi * follower.progress_m() / 5.0 + phase)
                : 0.0;
      const double operator_speed = teach ? speed * (1.0 + 0.1 * std::sin(0.7 * t_s + phase)) : speed;
      const Eigen::Vector2d cmd =
          follower.Control(pose, operator_speed, rig.robot.max_turn_rate_rad_s, wobble);
      robot.Command(cmd.x(), cmd.y());
      if (auto collision = robot.Step(env.ObstaclesAt(t))) {
        collision->time_s = TicksToSeconds(t0 - request.start) + collision->time_s;
        summary.collisions.push_back(*collision);
        break;
      }
      if (progress) progress((day + follower.progress_m() / follower.length_m()) / request.days);
    }
    // Final state, so the run ends with the robot's resting pose.
    const Ticks t_end = t0 + SecondsToTicks(robot.time_s());
    log.Finish(robot, t_end);
    summary.distance_m += robot.distance_m();
    ++summary.runs;
  }
}

}  // namespace evermap::sim::detail
