#include "evermap/eval/episodic_experiment.h"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "evermap/core/error.h"
#include "evermap/map/keyframe_reader.h"
#include "evermap/map/teach.h"
#include "evermap/memory/feature_memory.h"
#include "run_capture.h"

namespace evermap::eval {
namespace {

std::vector<NodeMemory> MemoryOf(const map::HybridMap& m) {
  std::vector<NodeMemory> out;
  for (const auto& [id, node] : m.nodes) {
    const memory::FeatureMemory& mem = node.adaptive.memory();
    out.push_back({id, static_cast<uint32_t>(mem.Count(memory::Store::kLongTerm)),
                   static_cast<uint32_t>(mem.Count(memory::Store::kShortTerm))});
  }
  return out;
}

std::string RawlogPath(const EpisodicOptions& o, const std::string& name) {
  return o.rawlog_dir.empty() ? std::string() : (std::filesystem::path(o.rawlog_dir) / name).string();
}

std::string RunName(size_t index, Robot robot, Ticks start) {
  std::string day = FormatIsoUtc(start).substr(0, 16);
  for (char& c : day) {
    if (c == ':') c = '-';
  }
  const std::string number = std::to_string(index + 1);
  return "run" + std::string(number.size() < 2 ? 2 - number.size() : 0, '0') + number + "_" + day + "_" +
         RobotName(robot);
}

}  // namespace

const char* RobotName(Robot robot) { return robot == Robot::kStatic ? "static" : "adaptive"; }

std::string EpisodicRun::failure() const {
  if (!run.collisions.empty()) return std::to_string(run.collisions.size()) + " collision(s)";
  if (run.outcome != navigation::RunOutcome::kArrived) {
    return std::string(navigation::RunOutcomeName(run.outcome)) + (run.reason.empty() ? "" : ": " + run.reason);
  }
  if (!run.reached_goal) return "stopped " + std::to_string(run.goal_distance_m) + " m from the last node";
  return "";
}

std::optional<std::string> EpisodicOptions::Validate() const {
  if (auto e = schedule.Validate()) return e;
  if (threads != 1 && threads != 2) return "threads = " + std::to_string(threads) + ": must be 1 or 2";
  return std::nullopt;
}

EpisodicResult RunEpisodicExperiment(const sim::World& world, const sim::RigOptions& rig,
                                     const sim::RecordOptions& record_options, const map::PipelineOptions& pipeline,
                                     const vision::FeatureOptions& features,
                                     const navigation::NavigationConfig& navigation, const EpisodicOptions& options,
                                     const std::function<void(size_t, size_t, Robot)>& progress) {
  if (auto e = options.Validate()) throw UsageError("episodic experiment: " + *e);
  const auto wall_start = std::chrono::steady_clock::now();
  EpisodicResult result;
  const vision::EquirectCamera camera = rig.panorama.Camera();
  map::KeyframeReadOptions keyframe_options;
  keyframe_options.label = rig.panorama.label;
  keyframe_options.camera = camera;
  keyframe_options.features = features;

  // Day 1: the teach run, its map and its true path.
  result.teach_time = TeachTime(options.schedule);
  {
    detail::RunCapture teach("simulator (" + world.name() + ", teach)", RawlogPath(options, "teach.rawlog"));
    const sim::RecordSummary summary =
        sim::Record(world, rig, record_options, sim::RecordRequest{sim::Scenario::kTeach, result.teach_time, 1}, teach);
    if (!summary.collisions.empty()) throw DataError("episodic experiment: the teach run collided");
    teach.Commit();
    result.taught = map::Teach(map::ReadKeyframes(teach, keyframe_options).keyframes, pipeline).map;
    result.taught.teach_source = teach.Name();
    result.taught_path = ReadTaughtPath(teach, result.taught);
  }
  result.route = navigation::ParseRoute(options.route, result.taught);

  const std::vector<Ticks> times = RunTimes(options.schedule);
  result.runs.resize(2 * times.size());
  const bool parallel = options.threads == 2 && navigation.navigator.avoid == navigation::AvoidStrategy::kPaper;
  std::mutex progress_mutex;
  size_t finished = 0;
  auto drive = [&](Robot robot, const map::HybridMap& m, size_t i, sim::ObservationSink* sink) {
    EpisodicRun& out = result.runs[2 * i + (robot == Robot::kAdaptive ? 1 : 0)];
    out.index = static_cast<int>(i);
    out.robot = robot;
    out.start = times[i];
    out.memory = MemoryOf(m);
    const NavigationSetup setup{m, pipeline, camera, features, navigation};
    SimNavigationRequest request;
    request.route = result.route;
    request.mode = robot == Robot::kStatic ? map::ViewMode::kStatic : map::ViewMode::kAdaptive;
    request.avoid = navigation.navigator.avoid;
    request.start = times[i];
    // Both robots start from the same pose on the same day.
    request.seed = options.schedule.seed * 1000 + i + 1;
    request.start_pose = SeededStartPose(result.taught_path.nodes.at(result.route.nodes.front()), request.seed);
    request.drive_mrpt_clock = !parallel;
    request.keep_keyframes = robot == Robot::kAdaptive;
    out.run = RunSimNavigation(world, rig, record_options, setup, result.taught_path, request, sink);
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(++finished, result.runs.size(), robot);
    }
  };

  // One robot's runs in schedule order; `after` (may be empty) runs after each.
  auto robot_runs = [&](Robot robot, const map::HybridMap& m, const std::function<void(EpisodicRun&)>& after) {
    for (size_t i = 0; i < times.size(); ++i) {
      const std::string name = RunName(i, robot, times[i]);
      std::unique_ptr<detail::RunCapture> rawlog;
      if (!options.rawlog_dir.empty()) {
        rawlog = std::make_unique<detail::RunCapture>(name, RawlogPath(options, name + ".rawlog"), false);
      }
      drive(robot, m, i, rawlog.get());
      if (rawlog) rawlog->Commit();
      if (after) after(result.runs[2 * i + (robot == Robot::kAdaptive ? 1 : 0)]);
    }
  };
  auto static_robot = [&] { robot_runs(Robot::kStatic, result.taught, {}); };
  auto adaptive_robot = [&] {
    result.adaptive = result.taught;
    robot_runs(Robot::kAdaptive, result.adaptive, [&](EpisodicRun& run) {
      // The night after the run: the day's update from the robot's own views
      // (the keyframes its navigator extracted).
      result.updates.push_back(map::ApplyDailyUpdate(result.adaptive, run.run.keyframes, pipeline));
      run.run.keyframes.clear();
      run.run.keyframes.shrink_to_fit();
    });
  };

  if (parallel) {
    std::exception_ptr failure;
    std::thread worker([&] {
      try {
        static_robot();
      } catch (...) {
        failure = std::current_exception();
      }
    });
    try {
      adaptive_robot();
    } catch (...) {
      worker.join();
      throw;
    }
    worker.join();
    if (failure) std::rethrow_exception(failure);
  } else {
    static_robot();
    adaptive_robot();
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace evermap::eval
