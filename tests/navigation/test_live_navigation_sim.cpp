// The live control loop (navigation/live_navigation.h) over the simulator's
// robot interface and camera (sim/nav_interface.h, sim/sim_panorama_source.h)
// on a loop clock that steps the simulation when the loop sleeps: the south
// leg of the office (a three-node map of rendered views, as in
// test_route_guide.cpp) driven to arrival; and a camera that stalls while
// the robot follows the route, which must stop the robot (stale steps)
// until frames come again, then arrive all the same. Scored on the
// simulator's true pose.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/map/hybrid_map.h"
#include "evermap/navigation/live_navigation.h"
#include "evermap/navigation/paper_avoidance.h"
#include "evermap/sim/environment.h"
#include "evermap/sim/nav_interface.h"
#include "evermap/sim/robot.h"
#include "evermap/sim/sim_panorama_source.h"
#include "rendered_views.h"

namespace evermap::navigation {
namespace {

constexpr double kY = 4.5;
constexpr double kNodeX[3] = {7.0, 9.0, 11.0};
const char* const kStart = "2026-11-03T10:00";

// Loop time t ns = simulated time start + t: sleeping steps the simulation.
class SimulationClock final : public LoopClock {
 public:
  SimulationClock(sim::SimNavInterface& robot, Ticks start) : robot_(robot), start_(start) {}
  int64_t NowNs() override { return (robot_.now() - start_) * 100; }
  void SleepUntilNs(int64_t t_ns) override {
    while (NowNs() < t_ns) robot_.Step();
  }

 private:
  sim::SimNavInterface& robot_;
  Ticks start_;
};

// The simulator's camera, frozen (no new frame) while the robot's time is
// in [stall_from_s, stall_to_s).
class StallingCamera final : public io::PanoramaSource {
 public:
  StallingCamera(sim::SimPanoramaSource& camera, const sim::SimNavInterface& robot, Ticks start, double from_s,
                 double to_s)
      : camera_(camera), robot_(robot), start_(start), from_s_(from_s), to_s_(to_s) {}
  std::optional<io::Panorama> Latest() override {
    const double t = TicksToSeconds(robot_.now() - start_);
    if (last_ && t >= from_s_ && t < to_s_) return last_;
    last_ = camera_.Latest();
    return last_;
  }

 private:
  sim::SimPanoramaSource& camera_;
  const sim::SimNavInterface& robot_;
  Ticks start_;
  double from_s_, to_s_;
  std::optional<io::Panorama> last_;
};

class LiveLoopSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    office_ = new testing::RenderedOffice(kStart);
    map_ = new map::HybridMap;
    for (map::NodeId id = 0; id < 3; ++id) {
      map::MapNode& n = map_->nodes[id];
      n.id = id;
      n.static_view = office_->ViewAt(kNodeX[id], kY, 0.0);
      map_->graph.poses[id] = Pose2D{kNodeX[id] - kNodeX[0], 0.0, 0.0};
    }
  }
  static void TearDownTestSuite() {
    delete map_;
    delete office_;
  }

  struct Drive {
    LiveNavigationRun run;
    std::vector<sim::Pose2> truth;  // at every step
    sim::Pose2 end = sim::Pose2::Zero();
  };

  // The robot from x = 7.1 along the leg, 0.05 m left of it, to node 2.
  static Drive DriveLeg(double stall_from_s, double stall_to_s) {
    const sim::World world = sim::World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini");
    const sim::RigOptions rig;
    const Ticks start = ParseIsoUtc(kStart);
    sim::SimRobot robot(rig.robot, rig.odometry, sim::Pose2(7.1, kY + 0.05, 0.0), 3);
    sim::Environment environment(world, rig.robot.height_m);
    sim::SimNavInterface interface(robot, environment, rig, start, 4, sim::SimNavInterface::ClockUse::kOwn);
    sim::SimPanoramaSource camera(interface, environment, rig.panorama, 0.5);
    StallingCamera panoramas(camera, interface, start, stall_from_s, stall_to_s);

    NavigatorOptions navigator_options;
    navigator_options.max_run_s = 120.0;
    auto guide = std::make_unique<RouteGuide>(*map_, ParseRoute("0..2", *map_), map::ViewMode::kStatic,
                                              RouteGuideOptions{}, HeadingOptions{}, map::LocaliseOptions{},
                                              vision::MatchOptions{}, vision::RelativePoseOptions{});
    RouteNavigator navigator(std::move(guide), std::make_unique<PaperAvoidance>(), office_->camera(),
                             map::testing::SimFeatures(), navigator_options);
    SimulationClock clock(interface, start);
    LiveNavigationOptions options;
    options.control_period_s = 0.1;
    options.max_run_s = 120.0;
    options.max_panorama_age_s = 1.0;
    options.clock = &clock;
    Drive d;
    d.run = RunLiveNavigation(navigator, interface, panoramas, options,
                              [&](const LiveStep&) { d.truth.push_back(interface.true_pose()); });
    d.end = interface.true_pose();
    return d;
  }

  static testing::RenderedOffice* office_;
  static map::HybridMap* map_;
};
testing::RenderedOffice* LiveLoopSim::office_ = nullptr;
map::HybridMap* LiveLoopSim::map_ = nullptr;

TEST_F(LiveLoopSim, DrivesTheLegToArrival) {
  const Drive d = DriveLeg(1e9, 1e9);
  EXPECT_EQ(d.run.outcome, LiveOutcome::kArrived) << d.run.reason;
  EXPECT_EQ(d.run.nodes_reached, 3u);
  EXPECT_EQ(d.run.timing.stale_steps, 0u);
  EXPECT_EQ(d.run.timing.overruns, 0u) << "the simulation clock does not move while a step works";
  EXPECT_GE(d.run.panoramas_used, 10u);
  EXPECT_NEAR(d.end.x(), kNodeX[2], 0.5);
  EXPECT_NEAR(d.end.y(), kY, 0.3);
  EXPECT_NEAR(d.run.length_m, kNodeX[2] - 7.1, 0.6) << "odometry path length";
  // Panoramas come every 0.5 s and are used at the next step: lag <= one control period.
  EXPECT_GE(d.run.mean_lag_ms, 0.0);
  EXPECT_LE(d.run.max_lag_ms, 100.0 + 1e-6);
}

TEST_F(LiveLoopSim, AStalledCameraStopsTheRobotUntilFramesComeAgain) {
  // Frozen from 4 s to 7 s of the run, while following the first leg.
  const Drive d = DriveLeg(4.0, 7.0);
  EXPECT_EQ(d.run.outcome, LiveOutcome::kArrived) << d.run.reason;
  std::vector<size_t> stale;
  for (size_t i = 0; i < d.run.steps.size(); ++i) {
    if (d.run.steps[i].stale) stale.push_back(i);
  }
  ASSERT_FALSE(stale.empty());
  EXPECT_EQ(d.run.timing.stale_steps, stale.size());
  // Stale from 1 s (max_panorama_age_s) after the last new frame (3.5 s)
  // until the camera resumes.
  EXPECT_GE(d.run.steps[stale.front()].wall_s, 4.45);
  EXPECT_LE(d.run.steps[stale.front()].wall_s, 4.65);
  EXPECT_GE(d.run.steps[stale.back()].wall_s, 6.8);
  EXPECT_LE(d.run.steps[stale.back()].wall_s, 7.1);
  EXPECT_EQ(stale.back() - stale.front() + 1, stale.size()) << "one stalled stretch";
  // The robot stood still meanwhile, once braked (first-order response,
  // 0.2 s time constant: 1 s after the stop it is within a millimetre).
  ASSERT_GT(stale.size(), 10u);
  const sim::Pose2& a = d.truth[stale.front() + 10];
  const sim::Pose2& b = d.truth[stale.back()];
  EXPECT_LT(std::hypot(b.x() - a.x(), b.y() - a.y()), 0.002);
  EXPECT_NEAR(d.end.x(), kNodeX[2], 0.5);
}

}  // namespace
}  // namespace evermap::navigation
