#include "evermap/navigation/live_navigation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <mrpt/core/Clock.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TTwist2D.h>
#include <mrpt/nav/reactive/CRobot2NavInterface.h>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/time.h"

namespace evermap::navigation {
namespace {

class SteadyClock final : public LoopClock {
 public:
  int64_t NowNs() override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void SleepUntilNs(int64_t t_ns) override {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t_ns)));
  }
};

std::optional<std::string> CheckPositive(const char* key, double value, double max) {
  if (std::isfinite(value) && value > 0.0 && value <= max) return std::nullopt;
  return std::string(key) + " = " + FormatFixed(value, 3) + ": expected a number in (0, " + FormatFixed(max, 0) + "]";
}

LiveOutcome FromRunOutcome(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kArrived: return LiveOutcome::kArrived;
    case RunOutcome::kLost: return LiveOutcome::kLost;
    case RunOutcome::kTimeout: return LiveOutcome::kTimeout;
    case RunOutcome::kRobotFailure:
    case RunOutcome::kRunning: break;
  }
  return LiveOutcome::kRobotFailure;
}

// The robot's clock now minus `stamp`, in ms (nullopt when the robot gives
// no pose: the next step reports that).
std::optional<double> RobotNowMinus(mrpt::nav::CRobot2NavInterface& robot, Ticks stamp) {
  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  mrpt::system::TTimeStamp now;
  std::string frame;
  if (!robot.getCurrentPoseAndSpeeds(pose, velocity, now, odometry, frame)) return std::nullopt;
  return TicksToSeconds(now.time_since_epoch().count() - stamp) * 1e3;
}

void StopQuietly(mrpt::nav::CRobot2NavInterface& robot, bool emergency) {
  try {
    robot.stop(emergency);
  } catch (...) {
    // Already on a failure path; the first error is the one to report.
  }
}

void Summarise(LiveNavigationRun& run, const std::vector<int64_t>& starts_ns) {
  LoopTiming& t = run.timing;
  t.steps = run.steps.size();
  for (size_t i = 1; i < starts_ns.size(); ++i) {
    const double p = static_cast<double>(starts_ns[i] - starts_ns[i - 1]) * 1e-9;
    t.mean_period_s += p;
    t.max_period_s = std::max(t.max_period_s, p);
  }
  if (starts_ns.size() > 1) t.mean_period_s /= static_cast<double>(starts_ns.size() - 1);
  double lag_sum = 0.0;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const LiveStep& s = run.steps[i];
    t.mean_step_ms += s.step_ms;
    t.max_step_ms = std::max(t.max_step_ms, s.step_ms);
    if (s.stale) ++t.stale_steps;
    if (s.lag_ms) {
      ++run.panoramas_used;
      lag_sum += *s.lag_ms;
      run.max_lag_ms = run.panoramas_used == 1 ? *s.lag_ms : std::max(run.max_lag_ms, *s.lag_ms);
    }
    if (i > 0) run.length_m += std::hypot(s.odometry.x - run.steps[i - 1].odometry.x,
                                          s.odometry.y - run.steps[i - 1].odometry.y);
  }
  if (!run.steps.empty()) t.mean_step_ms /= static_cast<double>(run.steps.size());
  if (run.panoramas_used > 0) run.mean_lag_ms = lag_sum / static_cast<double>(run.panoramas_used);
}

}  // namespace

LoopClock& SteadyLoopClock() {
  static SteadyClock clock;
  return clock;
}

const char* LiveOutcomeName(LiveOutcome outcome) {
  switch (outcome) {
    case LiveOutcome::kArrived: return "arrived";
    case LiveOutcome::kLost: return "lost";
    case LiveOutcome::kTimeout: return "timeout";
    case LiveOutcome::kRobotFailure: return "robot_failure";
    case LiveOutcome::kSensorsEnded: return "sensors_ended";
    case LiveOutcome::kInterrupted: return "interrupted";
  }
  return "?";
}

std::optional<std::string> LiveNavigationOptions::Validate() const {
  if (auto e = CheckPositive("control_period_s", control_period_s, 1.0)) return e;
  if (auto e = CheckPositive("max_run_s", max_run_s, 86400.0)) return e;
  if (auto e = CheckPositive("max_panorama_age_s", max_panorama_age_s, 3600.0)) return e;
  return std::nullopt;
}

LiveNavigationRun RunLiveNavigation(RouteNavigator& navigator, mrpt::nav::CRobot2NavInterface& robot,
                                    io::PanoramaSource& panoramas, const LiveNavigationOptions& options,
                                    const std::function<void(const LiveStep&)>& on_step) {
  if (auto e = options.Validate()) throw ConfigError("live navigation: " + *e);
  LoopClock& clock = options.clock ? *options.clock : SteadyLoopClock();
  const int64_t period_ns = std::llround(options.control_period_s * 1e9);
  const int64_t max_age_ns = std::llround(options.max_panorama_age_s * 1e9);
  const int64_t max_run_ns = std::llround(options.max_run_s * 1e9);

  LiveNavigationRun run;
  std::vector<int64_t> starts_ns;
  const int64_t begin_ns = clock.NowNs();
  int64_t due_ns = begin_ns;
  uint64_t seen_sequence = 0;
  int64_t seen_at_ns = begin_ns;
  const auto end = [&](LiveOutcome outcome, std::string reason) {
    run.outcome = outcome;
    run.reason = std::move(reason);
  };

  try {
    for (uint64_t index = 0;; ++index) {
      const int64_t start_ns = clock.NowNs();
      if (options.stop_requested && options.stop_requested()) {
        robot.stop(false);
        end(LiveOutcome::kInterrupted, "stopped by a signal");
        break;
      }
      if (options.sensors_ended) {
        if (std::optional<std::string> why = options.sensors_ended()) {
          robot.stop(true);
          end(LiveOutcome::kSensorsEnded, *why);
          break;
        }
      }
      if (start_ns - begin_ns > max_run_ns) {
        robot.stop(false);
        end(LiveOutcome::kTimeout, "the route was not completed within max_run_s (wall time)");
        break;
      }
      starts_ns.push_back(start_ns);

      LiveStep step;
      step.index = index;
      step.wall_s = static_cast<double>(start_ns - begin_ns) * 1e-9;
      if (const std::optional<io::Panorama> latest = panoramas.Latest(); latest && latest->sequence != seen_sequence) {
        seen_sequence = latest->sequence;
        seen_at_ns = start_ns;
      }
      const GuideState before = navigator.guide().state();
      step.stale = before == GuideState::kFollowing && start_ns - seen_at_ns > max_age_ns;
      RunOutcome outcome = RunOutcome::kRunning;
      if (step.stale) {
        if (!robot.stop(false)) {
          end(LiveOutcome::kRobotFailure, "the robot refused to stop while waiting for a fresh panorama");
          break;
        }
        step.odometry = run.steps.empty() ? Pose2D{} : run.steps.back().odometry;
        step.time_s = run.steps.empty() ? 0.0 : run.steps.back().time_s;
      } else {
        NavigatorStep s = navigator.Step(robot, panoramas);
        outcome = s.outcome;
        step.odometry = s.odometry;
        step.time_s = s.time_s;
        step.avoiding = s.drive.avoiding;
        if (s.sample) {
          step.lag_ms = RobotNowMinus(robot, s.sample->stamp);
          step.sample = std::move(s.sample);
        }
      }
      step.state = navigator.guide().state();
      step.nodes_reached = navigator.guide().nodes_reached();
      if (!run.steps.empty()) {
        const LiveStep& prev = run.steps.back();
        const double dt = step.time_s - prev.time_s;
        if (dt > 0.0) {
          step.speed_mps = std::hypot(step.odometry.x - prev.odometry.x, step.odometry.y - prev.odometry.y) / dt;
        }
      }
      const int64_t done_ns = clock.NowNs();
      step.step_ms = static_cast<double>(done_ns - start_ns) * 1e-6;
      if (on_step) on_step(step);
      run.steps.push_back(std::move(step));

      if (outcome != RunOutcome::kRunning) {
        end(FromRunOutcome(outcome), navigator.reason());
        break;
      }
      due_ns += period_ns;
      if (done_ns > due_ns) {
        ++run.timing.overruns;
        due_ns = done_ns;
      } else {
        clock.SleepUntilNs(due_ns);
      }
    }
  } catch (...) {
    StopQuietly(robot, true);
    throw;
  }
  run.nodes_reached = navigator.guide().nodes_reached();
  run.manoeuvres = navigator.manoeuvres();
  run.duration_s = static_cast<double>(clock.NowNs() - begin_ns) * 1e-9;
  Summarise(run, starts_ns);
  return run;
}

}  // namespace evermap::navigation
