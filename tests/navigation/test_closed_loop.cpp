// Closed loop in the simulator (issue 14, tests): the map taught from the
// shipped teach run (rawlogs/teach.rawlog) and updated with the day-2 route
// run, then the 10-node route 0..9 driven by evermap's RouteNavigator on the
// simulated robot behind MRPT's robot interface (eval/sim_navigation.h),
// scored on the TRUE trajectory against the teach run's true path.
//
// Every test reads one fixture built once (SetUpTestSuite), so
// tests/navigation/CMakeLists.txt runs this program as one ctest entry. The
// figures are printed so the closing notes can quote them. The short variant
// (EVERMAP_TEST_SCALE=short, the sanitizer pass) drives 7 of the 10 routes:
// the weekend run adaptive only, the parcel beside the leg with the paper's
// rules only; every test still drives and checks at least one route.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "evermap/core/angles.h"
#include "evermap/core/time.h"
#include "evermap/eval/sim_navigation.h"
#include "evermap/eval/taught_path.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/map/daily_update.h"
#include "evermap/map/teach.h"
#include "evermap/sim/world.h"
#include "sim_keyframes.h"
#include "test_files.h"

namespace evermap::navigation {
namespace {

struct Fixture {
  map::PipelineOptions pipeline;
  map::HybridMap map;
  eval::TaughtPath taught;
  sim::RigOptions rig;
  sim::RecordOptions record;
  vision::EquirectCamera camera = map::testing::SimCamera();
  vision::FeatureOptions features = map::testing::SimFeatures();
  NavigationConfig config;
  std::unique_ptr<sim::World> office;
  std::unique_ptr<sim::World> parcel_on_path;  // the delivery moved onto the east leg
};

Fixture* g = nullptr;

std::string OfficeText() {
  std::ifstream in(evermap::testing::SourceDir() / "ini/worlds/office.ini");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ClosedLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g = new Fixture;
    const std::string teach_path = (evermap::testing::SourceDir() / "rawlogs/teach.rawlog").string();
    const map::testing::SimRun teach = map::testing::ReadSimRawlog(teach_path);
    g->map = map::Teach(teach.keyframes, g->pipeline).map;
    const map::testing::SimRun day2 =
        map::testing::ReadSimRawlog((evermap::testing::SourceDir() / "rawlogs/route_day2.rawlog").string());
    map::ApplyDailyUpdate(g->map, day2.keyframes, g->pipeline);
    io::RawlogSource source(teach_path);
    g->taught = eval::ReadTaughtPath(source, g->map);
    g->office = std::make_unique<sim::World>(sim::World::FromString(OfficeText(), "office.ini"));
    std::string text = OfficeText();
    const std::string from = "xy = 14.45, 5.5";
    text.replace(text.find(from), from.size(), "xy = 13.45, 5.55");
    g->parcel_on_path = std::make_unique<sim::World>(sim::World::FromString(text, "office-parcel-on-path.ini"));
  }
  static void TearDownTestSuite() {
    delete g;
    g = nullptr;
  }

  static eval::SimNavigationRun Drive(const sim::World& world, const std::string& start, map::ViewMode mode,
                                      AvoidStrategy avoid, uint64_t seed = 1,
                                      const NavigationConfig* config = nullptr) {
    eval::SimNavigationRequest request;
    request.route = ParseRoute("0..9", g->map);
    request.mode = mode;
    request.avoid = avoid;
    request.start = ParseIsoUtc(start);
    request.seed = seed;
    request.start_pose = eval::SeededStartPose(g->taught.nodes.at(0), seed);
    const eval::NavigationSetup setup{g->map, g->pipeline, g->camera, g->features, config ? *config : g->config};
    const eval::SimNavigationRun run = eval::RunSimNavigation(world, g->rig, g->record, setup, g->taught, request);
    std::printf("%s %s %s seed %llu: %s, goal %.2f m, %zu/10 nodes, %.1f s, L %.2f m, B_E %.3f, lateral mean %.3f "
                "max %.3f m, %d collisions, %d manoeuvres\n",
                start.c_str(), std::string(map::ViewModeName(mode)).c_str(), AvoidStrategyName(avoid),
                static_cast<unsigned long long>(seed), RunOutcomeName(run.outcome), run.goal_distance_m,
                run.metrics.nodes_reached, run.metrics.duration_s, run.metrics.length_m, run.metrics.bending_energy,
                run.metrics.lateral_mean_m, run.metrics.lateral_max_m, run.metrics.collisions,
                run.metrics.avoidance_manoeuvres);
    return run;
  }

  static void ExpectGoodRun(const eval::SimNavigationRun& run) {
    EXPECT_EQ(run.outcome, RunOutcome::kArrived) << run.reason;
    EXPECT_TRUE(run.reached_goal) << "ended " << run.goal_distance_m << " m from the last node";
    EXPECT_EQ(run.metrics.nodes_reached, 10u);
    EXPECT_EQ(run.metrics.collisions, 0);
    EXPECT_LE(run.metrics.lateral_mean_m, 0.15);
  }
};

TEST_F(ClosedLoop, TheStartIsNearNodeZero) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    const sim::Pose2 p = eval::SeededStartPose(g->taught.nodes.at(0), seed);
    const Pose2D& n = g->taught.nodes.at(0);
    EXPECT_LE(std::hypot(p.x() - n.x, p.y() - n.y), 0.3);
    EXPECT_LE(std::abs(WrapToPi(p.z() - n.yaw)), 15.0 * 3.141592653589793 / 180.0);
  }
}

TEST_F(ClosedLoop, WeekdayStaticAndAdaptive) {
  ExpectGoodRun(Drive(*g->office, "2026-11-04T15:00", map::ViewMode::kStatic, AvoidStrategy::kPaper));
  ExpectGoodRun(Drive(*g->office, "2026-11-04T15:00", map::ViewMode::kAdaptive, AvoidStrategy::kPaper, 2));
}

TEST_F(ClosedLoop, WeekendStaticAndAdaptive) {
  if (!evermap::testing::ShortTestScale()) {
    ExpectGoodRun(Drive(*g->office, "2026-11-07T11:00", map::ViewMode::kStatic, AvoidStrategy::kPaper, 3));
  }
  ExpectGoodRun(Drive(*g->office, "2026-11-07T11:00", map::ViewMode::kAdaptive, AvoidStrategy::kPaper, 4));
}

TEST_F(ClosedLoop, ThePaperRuleAloneStraysFurtherThanWithTheLateralCorrection) {
  NavigationConfig paper = g->config;
  paper.guide.lateral_gain = 0.0;
  paper.navigator.max_run_s = 150.0;
  const eval::SimNavigationRun corrected =
      Drive(*g->office, "2026-11-04T10:00", map::ViewMode::kStatic, AvoidStrategy::kPaper, 5);
  const eval::SimNavigationRun uncorrected =
      Drive(*g->office, "2026-11-04T10:00", map::ViewMode::kStatic, AvoidStrategy::kPaper, 5, &paper);
  std::printf("lateral mean: corrected (gain %.2f) %.3f m, paper's rule %.3f m\n", g->config.guide.lateral_gain,
              corrected.metrics.lateral_mean_m, uncorrected.metrics.lateral_mean_m);
  EXPECT_LT(corrected.metrics.lateral_mean_m, uncorrected.metrics.lateral_mean_m);
  EXPECT_GE(corrected.metrics.nodes_reached, uncorrected.metrics.nodes_reached);
}

TEST_F(ClosedLoop, TheParcelBesideTheEastLegIsPassedByBothStrategies) {
  // Day 27 (2026-11-28): the world delivers the parcel beside the east leg.
  std::vector<AvoidStrategy> strategies = {AvoidStrategy::kPaper, AvoidStrategy::kPtg};
  if (evermap::testing::ShortTestScale()) strategies.pop_back();
  for (AvoidStrategy avoid : strategies) {
    const eval::SimNavigationRun run = Drive(*g->office, "2026-11-28T12:00", map::ViewMode::kAdaptive, avoid, 6);
    EXPECT_EQ(run.metrics.collisions, 0) << AvoidStrategyName(avoid);
    EXPECT_EQ(run.outcome, RunOutcome::kArrived) << AvoidStrategyName(avoid) << ": " << run.reason;
  }
}

TEST_F(ClosedLoop, TheParcelOnTheEastLegIsAvoidedByBothStrategies) {
  // The same delivery moved onto the path: a 0.8 m box across the east leg.
  for (AvoidStrategy avoid : {AvoidStrategy::kPaper, AvoidStrategy::kPtg}) {
    const eval::SimNavigationRun run =
        Drive(*g->parcel_on_path, "2026-11-28T12:00", map::ViewMode::kAdaptive, avoid, 7);
    EXPECT_EQ(run.metrics.collisions, 0) << AvoidStrategyName(avoid);
    EXPECT_GE(run.metrics.avoidance_manoeuvres, 1) << AvoidStrategyName(avoid) << ": the box was not in the way";
    EXPECT_GE(run.metrics.nodes_reached, 6u) << AvoidStrategyName(avoid) << ": did not get past the box";
  }
}

}  // namespace
}  // namespace evermap::navigation
