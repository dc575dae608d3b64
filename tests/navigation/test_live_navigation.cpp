// The live control loop (navigation/live_navigation.h) on a scripted robot
// (fake_robot.h) and a loop clock that only moves when the loop sleeps or a
// test says work took time, so the schedule is exact and nothing sleeps.
// The route guide has a two-node map whose views are empty and no panorama
// ever arrives, so the navigator stays localising (the robot held still)
// and every way the loop can end is reached by the loop's own rules.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "evermap/core/error.h"
#include "evermap/io/panorama_source.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/navigation/live_navigation.h"
#include "evermap/navigation/paper_avoidance.h"
#include "fake_robot.h"

namespace evermap::navigation {
namespace {

using evermap::testing::FakeRobot;

// Loop time = the robot's time: sleeping advances both.
class FakeClock final : public LoopClock {
 public:
  explicit FakeClock(FakeRobot& robot) : robot_(robot) {}
  int64_t NowNs() override { return now_ns_; }
  void SleepUntilNs(int64_t t_ns) override {
    ASSERT_GE(t_ns, now_ns_);
    Spend(t_ns - now_ns_);
    ++sleeps_;
  }
  // Work that takes `ns` (the robot keeps moving meanwhile).
  void Spend(int64_t ns) {
    robot_.Advance(static_cast<double>(ns) * 1e-9);
    now_ns_ += ns;
  }
  int sleeps() const { return sleeps_; }

 private:
  FakeRobot& robot_;
  int64_t now_ns_ = 1'000'000'000;
  int sleeps_ = 0;
};

class NoPanoramas final : public io::PanoramaSource {
 public:
  std::optional<io::Panorama> Latest() override {
    ++calls;
    if (throw_at && calls == *throw_at) throw std::runtime_error("camera exploded");
    return std::nullopt;
  }
  int calls = 0;
  std::optional<int> throw_at;
};

class LiveLoop : public ::testing::Test {
 protected:
  LiveLoop() : clock_(robot_) {
    for (map::NodeId id = 0; id < 2; ++id) {
      map_.nodes[id].id = id;
      map_.graph.poses[id] = Pose2D{2.0 * id, 0.0, 0.0};
    }
    options_.control_period_s = 0.1;
    options_.max_run_s = 100.0;
    options_.clock = &clock_;
  }

  RouteNavigator Navigator(double navigator_max_run_s = 1000.0) {
    NavigatorOptions o;
    o.max_run_s = navigator_max_run_s;
    auto guide = std::make_unique<RouteGuide>(map_, ParseRoute("0..1", map_), map::ViewMode::kStatic,
                                              RouteGuideOptions{}, HeadingOptions{}, map::LocaliseOptions{},
                                              vision::MatchOptions{}, vision::RelativePoseOptions{});
    return RouteNavigator(std::move(guide), std::make_unique<PaperAvoidance>(), vision::EquirectCamera(64, 32, -0.5, 0.5),
                          vision::FeatureOptions{}, o);
  }

  LiveNavigationRun Run(RouteNavigator& navigator) {
    return RunLiveNavigation(navigator, robot_, panoramas_, options_);
  }

  bool LastCommandIsStop() const { return !robot_.commands().empty() && robot_.commands().back().stop; }

  map::HybridMap map_;
  FakeRobot robot_;
  FakeClock clock_;
  NoPanoramas panoramas_;
  LiveNavigationOptions options_;
};

TEST_F(LiveLoop, KeepsTheControlPeriodAndTimesOutInWallTime) {
  options_.max_run_s = 1.0;
  RouteNavigator navigator = Navigator();
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kTimeout);
  EXPECT_NE(run.reason.find("max_run_s"), std::string::npos) << run.reason;
  // Steps at 0, 0.1, ..., 1.0 s; the one due at 1.1 s ends the run.
  ASSERT_EQ(run.steps.size(), 11u);
  EXPECT_EQ(run.timing.steps, 11u);
  EXPECT_EQ(run.timing.overruns, 0u);
  EXPECT_NEAR(run.timing.mean_period_s, 0.1, 1e-9);
  EXPECT_NEAR(run.timing.max_period_s, 0.1, 1e-9);
  EXPECT_NEAR(run.duration_s, 1.1, 1e-9);
  for (size_t i = 0; i < run.steps.size(); ++i) {
    EXPECT_NEAR(run.steps[i].wall_s, 0.1 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(run.steps[i].time_s, 0.1 * static_cast<double>(i), 1e-6);  // the robot's clock went along
    EXPECT_EQ(run.steps[i].state, GuideState::kLocalising);
    EXPECT_FALSE(run.steps[i].stale) << "never stale while localising";
  }
  EXPECT_EQ(panoramas_.calls, 22) << "the loop's freshness check and the navigator each ask once per step";
  EXPECT_TRUE(LastCommandIsStop());
  EXPECT_EQ(run.panoramas_used, 0u);
}

TEST_F(LiveLoop, AnOverrunningStepStartsTheNextAtOnceWithoutCatchingUp) {
  options_.max_run_s = 1.0;
  int calls = 0;
  options_.stop_requested = [&] {
    ++calls;
    clock_.Spend(150'000'000);  // every step takes 150 ms of a 100 ms slot
    return false;
  };
  RouteNavigator navigator = Navigator();
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kTimeout);
  // Steps start at 0, 0.15, ..., 0.9 s; the one at 1.05 s times out.
  ASSERT_EQ(run.steps.size(), 7u);
  EXPECT_EQ(run.timing.overruns, 7u);
  EXPECT_EQ(clock_.sleeps(), 0);
  EXPECT_NEAR(run.timing.mean_period_s, 0.15, 1e-9);
  EXPECT_NEAR(run.timing.max_step_ms, 150.0, 1e-6);
  EXPECT_NEAR(run.timing.mean_step_ms, 150.0, 1e-6);
}

TEST_F(LiveLoop, ASignalStopsTheRobotAndEndsTheRun) {
  int calls = 0;
  options_.stop_requested = [&] { return ++calls == 4; };
  RouteNavigator navigator = Navigator();
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kInterrupted);
  EXPECT_EQ(run.steps.size(), 3u);
  EXPECT_EQ(robot_.commands().size(), 4u) << "a stop per localising step, then the loop's own";
  EXPECT_TRUE(LastCommandIsStop());
  EXPECT_STREQ(LiveOutcomeName(run.outcome), "interrupted");
}

TEST_F(LiveLoop, EndedSensorsStopTheRobotWithTheirReason) {
  int calls = 0;
  options_.sensors_ended = [&]() -> std::optional<std::string> {
    if (++calls < 3) return std::nullopt;
    return std::string("every sensor has ended");
  };
  RouteNavigator navigator = Navigator();
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kSensorsEnded);
  EXPECT_EQ(run.reason, "every sensor has ended");
  EXPECT_EQ(run.steps.size(), 2u);
  EXPECT_EQ(robot_.commands().size(), 3u);
  EXPECT_TRUE(LastCommandIsStop());
}

TEST_F(LiveLoop, TheNavigatorsOwnOutcomeEndsTheLoop) {
  RouteNavigator navigator = Navigator(0.35);  // robot clock
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kTimeout);
  EXPECT_EQ(run.reason, navigator.reason());
  EXPECT_EQ(run.steps.size(), 5u) << "robot times 0 .. 0.4 s";
}

TEST_F(LiveLoop, ARobotThatGivesNoPoseIsARobotFailure) {
  FakeRobot::Refusals refuse;
  refuse.pose = true;
  robot_.Refuse(refuse);
  RouteNavigator navigator = Navigator();
  const LiveNavigationRun run = Run(navigator);
  EXPECT_EQ(run.outcome, LiveOutcome::kRobotFailure);
  EXPECT_STREQ(LiveOutcomeName(run.outcome), "robot_failure");
  EXPECT_EQ(run.steps.size(), 1u);
}

TEST_F(LiveLoop, AnExceptionInAStepStopsTheRobotAndPropagates) {
  panoramas_.throw_at = 5;  // the third step's freshness check
  RouteNavigator navigator = Navigator();
  EXPECT_THROW(Run(navigator), std::runtime_error);
  // A stop per localising step, then the loop's own.
  ASSERT_EQ(robot_.commands().size(), 3u);
  EXPECT_TRUE(LastCommandIsStop());
}

TEST_F(LiveLoop, InvalidOptionsAreAConfigErrorNamingTheKey) {
  RouteNavigator navigator = Navigator();
  options_.control_period_s = 0.0;
  try {
    Run(navigator);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("control_period_s = 0.000: expected a number in (0, 1]"), std::string::npos)
        << e.what();
  }
  options_.control_period_s = 0.1;
  options_.max_panorama_age_s = -1.0;
  EXPECT_THROW(Run(navigator), ConfigError);
  EXPECT_TRUE(robot_.commands().empty()) << "nothing was commanded";
}

}  // namespace
}  // namespace evermap::navigation
