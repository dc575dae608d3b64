// The eight-week episodic navigation experiment (Dayoub et al. §6; issue
// 15), in the simulated office, in process:
//  1. day 1: the teach run (sim teach scenario, streamed in process) builds
//     the map (map::Teach); its ground truth is the taught path for scoring;
//  2. the schedule's runs (episodic_schedule.h): at each run time two robots
//     drive the route closed loop from the same teach map
//     (eval/sim_navigation.h) - the STATIC robot with the teach views, never
//     updated, and the ADAPTIVE robot with the STM/LTM memory - each from a
//     seeded start near the first node;
//  3. after each run's day the adaptive map gets that day's update ("sleep",
//     map::ApplyDailyUpdate) from the adaptive robot's own panoramas.
// The two robots are independent (the static map never changes), so they
// run in two threads when `threads` is 2 and the drive strategy allows it
// (the paper's rules; MRPT's PTG navigator needs the process-wide MRPT clock
// and runs serially). A run that fails (collision, lost, timeout) is kept
// with its reason and the experiment goes on.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "evermap/eval/episodic_schedule.h"
#include "evermap/eval/sim_navigation.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/hybrid_map.h"

namespace evermap::eval {

struct EpisodicOptions {
  EpisodicSchedule schedule;
  std::string route = "";        // route text (navigation/route.h); "" = every node in order
  int threads = 2;               // 1 or 2
  std::string rawlog_dir;        // "" = keep no rawlogs; else teach.rawlog and one per run and robot
  std::optional<std::string> Validate() const;
};

enum class Robot { kStatic, kAdaptive };
const char* RobotName(Robot robot);

// Memory sizes of one node of the map a run used.
struct NodeMemory {
  map::NodeId node = 0;
  uint32_t ltm = 0;
  uint32_t stm = 0;
};

struct EpisodicRun {
  int index = 0;            // 0-based, in schedule order
  Robot robot = Robot::kStatic;
  Ticks start = 0;
  SimNavigationRun run;     // outcome, trajectory, samples, metrics
  std::vector<NodeMemory> memory;  // of the map the run used (before that night's update)
  bool failed() const { return !run.reached_goal || !run.collisions.empty(); }
  std::string failure() const;  // "" when it did not fail
};

struct EpisodicResult {
  Ticks teach_time = 0;
  map::HybridMap taught;            // the teach map (the static robot's, unchanged)
  map::HybridMap adaptive;          // the adaptive map after the last update
  TaughtPath taught_path;
  navigation::Route route;
  std::vector<EpisodicRun> runs;    // per schedule slot: static then adaptive
  std::vector<map::UpdateResult> updates;  // one per run day, in order
  double wall_s = 0.0;
};

// `progress` (may be empty, called from the worker threads under a lock):
// (runs finished, runs in all, the robot of the one just finished).
EpisodicResult RunEpisodicExperiment(const sim::World& world, const sim::RigOptions& rig,
                                     const sim::RecordOptions& record_options, const map::PipelineOptions& pipeline,
                                     const vision::FeatureOptions& features,
                                     const navigation::NavigationConfig& navigation, const EpisodicOptions& options,
                                     const std::function<void(size_t, size_t, Robot)>& progress = {});

}  // namespace evermap::eval
