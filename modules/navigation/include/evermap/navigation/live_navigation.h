// The closed loop of a real robot (`evermap navigate --live`): the
// RouteNavigator (route_navigator.h) steps a robot interface (typically a
// robot-base plugin, robot_plugin.h) against a live panorama source
// (io/live_panorama_source.h) every control_period_s of WALL time. The
// simulator's loop (eval/sim_navigation.h) runs on simulated time and scores
// against ground truth; this one has no ground truth and reports what the
// robot itself knows (odometry, the guide's samples) plus how well the loop
// kept its rate.
//
// One loop iteration:
//  1. stop_requested (SIGINT/SIGTERM) -> robot.stop(false), kInterrupted.
//  2. sensors_ended gives a reason (the panorama source has finished: every
//     sensor ended, or recording failed) -> robot.stop(true), kSensorsEnded.
//  3. The wall time since the loop began exceeds max_run_s -> robot.stop,
//     kTimeout (the navigator times out on the robot's clock as well).
//  4. Panorama freshness: while the last NEW panorama (a new sequence
//     number of Latest()) was seen more than max_panorama_age_s ago on the
//     loop clock, and the navigator has left localising, the robot is
//     stopped instead of driven on a stale heading (a stalled camera);
//     the step is counted as stale and the loop goes on.
//  5. Otherwise RouteNavigator::Step; its outcome ends the loop (arrived,
//     lost, timeout, robot failure).
//  6. The next iteration starts control_period_s after the previous one
//     was due; a step that overruns its slot starts the next at once (no
//     catching up with a burst of steps) and is counted as an overrun.
// Any exception from a step (e.g. an interface call that throws, a corrupt
// panorama) stops the robot (stop(true), its own exceptions swallowed)
// and propagates.
//
// Every call on the robot comes from the calling thread
// (robot_plugin_abi.h). The loop clock is injectable so tests can run it
// without sleeping; the default is std::chrono::steady_clock.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/pose2d.h"
#include "evermap/navigation/route_guide.h"
#include "evermap/navigation/route_navigator.h"

namespace evermap::navigation {

// Monotonic time for the loop's schedule.
class LoopClock {
 public:
  virtual ~LoopClock() = default;
  virtual int64_t NowNs() = 0;
  virtual void SleepUntilNs(int64_t t_ns) = 0;
};
// std::chrono::steady_clock and std::this_thread::sleep_until.
LoopClock& SteadyLoopClock();

enum class LiveOutcome { kArrived, kLost, kTimeout, kRobotFailure, kSensorsEnded, kInterrupted };
// "arrived" | "lost" | "timeout" | "robot_failure" | "sensors_ended" | "interrupted"
const char* LiveOutcomeName(LiveOutcome outcome);

struct LiveNavigationOptions {
  double control_period_s = 0.1;    // [navigation] control_period_s
  double max_run_s = 600.0;         // wall time; [navigation] max_run_s
  double max_panorama_age_s = 2.0;  // step 4
  std::function<bool()> stop_requested;                        // may be empty
  std::function<std::optional<std::string>()> sensors_ended;  // may be empty
  LoopClock* clock = nullptr;       // null: SteadyLoopClock()
  std::optional<std::string> Validate() const;
};

// One control iteration.
struct LiveStep {
  uint64_t index = 0;
  double wall_s = 0.0;           // loop clock, since the loop began
  double time_s = 0.0;           // robot clock, since the navigator's first step
  Pose2D odometry;               // the interface's pose
  double speed_mps = 0.0;        // odometry distance / robot time since the previous step
  GuideState state = GuideState::kLocalising;
  size_t nodes_reached = 0;
  bool avoiding = false;
  bool stale = false;            // step 4: stopped for want of a fresh panorama
  double step_ms = 0.0;          // how long the step took (loop clock)
  // With a processed panorama: the guide's sample and the capture-to-use
  // lag: the robot's clock after the step (one more getCurrentPoseAndSpeeds)
  // minus the panorama's stamp, so it includes the sensor pipeline and the
  // panorama's processing. Both clocks are mrpt::Clock (robot_plugin_abi.h):
  // wall time on hardware, the simulation's time for the simulator.
  std::optional<GuideSample> sample;
  std::optional<double> lag_ms;
};

struct LoopTiming {
  uint64_t steps = 0;
  uint64_t overruns = 0;         // steps that took longer than their slot
  uint64_t stale_steps = 0;
  double mean_period_s = 0.0;    // between the starts of consecutive steps
  double max_period_s = 0.0;
  double mean_step_ms = 0.0;
  double max_step_ms = 0.0;
};

struct LiveNavigationRun {
  LiveOutcome outcome = LiveOutcome::kInterrupted;
  std::string reason;            // when not arrived
  std::vector<LiveStep> steps;   // every iteration (samples included)
  LoopTiming timing;
  uint64_t panoramas_used = 0;   // processed by the guide
  double mean_lag_ms = 0.0;      // over the processed panoramas
  double max_lag_ms = 0.0;
  size_t nodes_reached = 0;
  int manoeuvres = 0;
  double duration_s = 0.0;       // wall time of the loop
  double length_m = 0.0;         // odometry path length
};

// `on_step` (may be empty) sees every iteration as it happens (progress
// output). ConfigError for invalid options.
LiveNavigationRun RunLiveNavigation(RouteNavigator& navigator, mrpt::nav::CRobot2NavInterface& robot,
                                    io::PanoramaSource& panoramas, const LiveNavigationOptions& options,
                                    const std::function<void(const LiveStep&)>& on_step = {});

}  // namespace evermap::navigation
