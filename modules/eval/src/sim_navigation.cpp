#include "evermap/eval/sim_navigation.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <mrpt/obs/CObservationImage.h>

#include "evermap/sim/drive_log.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/nav_interface.h"
#include "evermap/sim/robot.h"
#include "evermap/sim/sim_panorama_source.h"

namespace evermap::eval {
namespace {

// Independent streams for the robot's odometry, the sonar the navigator
// senses and the sensors the recorder logs.
uint64_t StreamSeed(uint64_t seed, uint64_t stream) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

sim::Pose2 SeededStartPose(const Pose2D& node, uint64_t seed, double max_offset_m, double max_yaw_rad) {
  std::mt19937_64 rng(StreamSeed(seed, 7));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = max_offset_m * std::sqrt(unit(rng));
  const double a = 2.0 * std::numbers::pi * unit(rng);
  const double yaw = max_yaw_rad * (2.0 * unit(rng) - 1.0);
  return sim::Pose2(node.x + r * std::cos(a), node.y + r * std::sin(a), node.yaw + yaw);
}

SimNavigationRun RunSimNavigation(const sim::World& world, const sim::RigOptions& rig,
                                  const sim::RecordOptions& record_options, const NavigationSetup& setup,
                                  const TaughtPath& taught, const SimNavigationRequest& request,
                                  sim::ObservationSink* record,
                                  const std::function<void(double, size_t)>& progress) {
  SimNavigationRun run;
  sim::SimRobot robot(rig.robot, rig.odometry, request.start_pose, StreamSeed(request.seed, 0));
  sim::Environment environment(world, rig.robot.height_m);
  if (!request.drive_mrpt_clock && request.avoid == navigation::AvoidStrategy::kPtg) {
    throw std::invalid_argument("RunSimNavigation: the PTG strategy needs the MRPT clock driven");
  }
  sim::SimNavInterface interface(robot, environment, rig, request.start, StreamSeed(request.seed, 1),
                                 request.drive_mrpt_clock ? sim::SimNavInterface::ClockUse::kDriveMrptClock
                                                          : sim::SimNavInterface::ClockUse::kOwn);
  std::mt19937_64 record_rng(StreamSeed(request.seed, 2));
  std::optional<sim::DriveLog> log;
  if (record) log.emplace(rig, record_options, *record, record_rng);
  sim::SimPanoramaSource camera(interface, environment, rig.panorama, record_options.panorama_period_s,
                                [record](const mrpt::obs::CObservationImage& image) {
                                  if (record) record->Add(image);
                                });

  const navigation::NavigationConfig& config = setup.navigation;
  auto guide = std::make_unique<navigation::RouteGuide>(setup.map, request.route, request.mode, config.guide,
                                                        config.heading, setup.pipeline.localise,
                                                        setup.pipeline.matching, setup.pipeline.pose);
  auto strategy = navigation::MakeDriveStrategy(request.avoid, config, interface);
  run.strategy = std::string(strategy->name());
  navigation::RouteNavigator navigator(std::move(guide), std::move(strategy), setup.camera, setup.features,
                                       config.navigator);

  const int steps_per_control =
      std::max(1, static_cast<int>(std::lround(config.navigator.control_period_s / rig.robot.step_s)));
  bool in_contact = false;
  for (int64_t step = 0;; ++step) {
    const Ticks t = interface.now();
    if (log) log->Sense(robot, environment, t);
    if (step % steps_per_control == 0) {
      navigation::NavigatorStep s = navigator.Step(interface, camera);
      run.trajectory.push_back({robot.time_s(), robot.true_pose(), s.odometry, s.drive.avoiding});
      if (s.keyframe && request.keep_keyframes) run.keyframes.push_back(std::move(*s.keyframe));
      if (s.sample) {
        run.samples.push_back(*s.sample);
        if (progress) progress(robot.time_s(), navigator.guide().nodes_reached());
      }
      if (s.outcome != navigation::RunOutcome::kRunning) break;
    }
    const std::optional<sim::Collision> collision = interface.Step();
    if (collision && !in_contact) run.collisions.push_back(*collision);
    in_contact = collision.has_value();
  }
  if (log) log->Finish(robot, interface.now());

  run.outcome = navigator.outcome();
  run.reason = navigator.reason();
  run.panoramas = camera.captured();
  std::vector<navigation::Point2> driven;
  for (const DrivenSample& d : run.trajectory) driven.push_back({d.truth.x(), d.truth.y()});
  const std::vector<navigation::Point2> reference = taught.points();
  run.metrics = navigation::ComputeRunMetrics(driven, reference, request.route, run.samples,
                                              navigator.guide().nodes_reached());
  run.metrics.duration_s = robot.time_s();
  run.metrics.collisions = static_cast<int>(run.collisions.size());
  run.metrics.avoidance_manoeuvres = navigator.manoeuvres();
  const auto goal = taught.nodes.find(request.route.nodes.back());
  if (goal != taught.nodes.end()) {
    const sim::Pose2 end = robot.true_pose();
    run.goal_distance_m = std::hypot(end.x() - goal->second.x, end.y() - goal->second.y);
    run.reached_goal = run.outcome == navigation::RunOutcome::kArrived && run.goal_distance_m <= request.goal_radius_m;
  }
  return run;
}

}  // namespace evermap::eval
