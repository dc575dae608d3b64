// Recording scenarios in the shipped office world: determinism, content,
// the navigation interface. The rawlog-edit check lives in tests/e2e.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/kinematics/CVehicleVelCmd_DiffDriven.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>

#include "evermap/core/error.h"
#include "evermap/sim/nav_interface.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/world.h"

namespace evermap::sim {
namespace {

World Office() { return World::Load(std::string(EVERMAP_SOURCE_DIR) + "/ini/worlds/office.ini"); }

// Serialises every observation (the rawlog bytes) and keeps a copy.
class MemorySink : public ObservationSink {
 public:
  void Add(const mrpt::obs::CObservation& obs) override {
    auto archive = mrpt::serialization::archiveFrom(stream_);
    archive << obs;
    labels.push_back(obs.sensorLabel);
    stamps.push_back(obs.timestamp.time_since_epoch().count());
    if (const auto* c = dynamic_cast<const mrpt::obs::CObservationComment*>(&obs)) places.insert(c->text);
    if (const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(&obs)) {
      pano_sizes.insert({static_cast<int>(img->image.getWidth()), static_cast<int>(img->image.getHeight())});
    }
    if (const auto* rgbd = dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(&obs)) {
      rgbd_valid_pixels += (rgbd->rangeImage.array() > 0).count();
      rgbd_points += rgbd->points3D_x.size();
    }
  }
  std::vector<uint8_t> Bytes() const {
    const auto* p = static_cast<const uint8_t*>(stream_.getRawBufferData());
    return {p, p + stream_.getTotalBytesCount()};
  }
  std::vector<std::string> labels;
  std::vector<Ticks> stamps;
  std::set<std::string> places;
  std::set<std::pair<int, int>> pano_sizes;
  long rgbd_valid_pixels = 0;
  size_t rgbd_points = 0;

 private:
  mrpt::io::CMemoryStream stream_;
};

RecordOptions ShortPatrol(int threads) {
  RecordOptions o;
  o.patrol_period_min = 720;  // two rounds a day: 16 visits
  o.threads = threads;
  return o;
}

TEST(Recorder, PatrolIsDeterministicAndThreadCountIndependent) {
  const World world = Office();
  const RigOptions rig;
  const RecordRequest request{Scenario::kPatrol, ParseIsoUtc("2026-11-03T00:00"), 1};
  MemorySink a, b, c;
  const RecordSummary sa = Record(world, rig, ShortPatrol(2), request, a);
  Record(world, rig, ShortPatrol(2), request, b);
  Record(world, rig, ShortPatrol(1), request, c);
  EXPECT_EQ(a.Bytes(), b.Bytes());
  EXPECT_EQ(a.Bytes(), c.Bytes());

  EXPECT_EQ(sa.runs, 16);
  // Per visit: ground truth, place, odometry, sonar, panorama, RGB-D.
  EXPECT_EQ(sa.observations, 16u * 6u);
  EXPECT_EQ(sa.observations_by_label.at("PANO"), 16u);
  EXPECT_EQ(sa.observations_by_label.at("RGBD"), 16u);
  EXPECT_EQ(sa.observations_by_label.at("GROUND_TRUTH"), 16u);
  EXPECT_EQ(a.places.size(), world.places().size());
  EXPECT_EQ(a.pano_sizes, (std::set<std::pair<int, int>>{{1024, 320}}));
  // The RGB-D camera sees the office: most pixels have depth, points decimated 4x4.
  EXPECT_GT(a.rgbd_valid_pixels, 16L * 320 * 240 / 2);
  EXPECT_GT(a.rgbd_points, 16u * 80 * 60 / 2);
  EXPECT_TRUE(std::is_sorted(a.stamps.begin(), a.stamps.end()));
}

TEST(Recorder, DifferentSeedsGiveDifferentRecordings) {
  const World world = Office();
  const RecordRequest request{Scenario::kPatrol, ParseIsoUtc("2026-11-03T00:00"), 1};
  RecordOptions other = ShortPatrol(2);
  other.seed = 2;
  MemorySink a, b;
  Record(world, RigOptions{}, ShortPatrol(2), request, a);
  Record(world, RigOptions{}, other, request, b);
  EXPECT_NE(a.Bytes(), b.Bytes());
}

TEST(Recorder, TeachDrivesTheWholeLoopWithoutCollision) {
  const World world = Office();
  RecordOptions o;
  o.sonar_period_s = 0.5;
  MemorySink sink;
  const RecordSummary s =
      Record(world, RigOptions{}, o, {Scenario::kTeach, ParseIsoUtc("2026-11-02T08:00"), 1}, sink);
  EXPECT_TRUE(s.collisions.empty());
  EXPECT_EQ(s.runs, 1);
  double route_m = 0;
  const auto& nodes = world.route();
  for (size_t i = 0; i < nodes.size(); ++i) route_m += (nodes[(i + 1) % nodes.size()].xy - nodes[i].xy).norm();
  // Pure pursuit cuts the corners a little; the operator sways a little.
  EXPECT_NEAR(s.distance_m, route_m, 0.1 * route_m);
  const double duration_s = TicksToSeconds(s.last - s.first);
  EXPECT_NEAR(static_cast<double>(s.observations_by_label.at("PANO")), std::floor(duration_s) + 1, 2.0);
  EXPECT_GT(s.observations_by_label.at("SONAR"), 0u);
  EXPECT_EQ(s.observations_by_label.count("RGBD"), 0u);  // rgbd_period_s = 0 while driving
}

TEST(Recorder, RejectsTeachOverSeveralDays) {
  MemorySink sink;
  EXPECT_THROW(Record(Office(), RigOptions{}, RecordOptions{}, {Scenario::kTeach, 0, 3}, sink), UsageError);
}

TEST(SimNavInterface, DrivesThroughMrptCommandsAndReportsACollision) {
  const World world = Office();
  const RigOptions rig;
  const Ticks start = ParseIsoUtc("2026-11-07T03:00");  // Saturday night: nobody around
  Environment environment(world, rig.robot.height_m);
  const Place& place = world.places().front();
  SimRobot robot(rig.robot, rig.odometry, {place.xy.x(), place.xy.y(), place.yaw}, 9);
  SimNavInterface nav(robot, environment, rig, start, 9);

  mrpt::maps::CSimplePointsMap obstacles;
  mrpt::system::TTimeStamp stamp;
  ASSERT_TRUE(nav.senseObstacles(obstacles, stamp));
  EXPECT_GT(obstacles.size(), 0u);  // sonar echoes from the office around the place

  mrpt::kinematics::CVehicleVelCmd_DiffDriven cmd;
  cmd.lin_vel = 0.4;
  cmd.ang_vel = 0.0;
  ASSERT_TRUE(nav.changeSpeeds(cmd));
  std::optional<Collision> hit;
  for (int i = 0; i < 10000 && !hit; ++i) hit = nav.Step();  // up to 200 s: the office is 20 m wide
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(nav.collisions().size(), 1u);
  EXPECT_GT(nav.getNavigationTime(), 0.0);

  mrpt::math::TPose2D pose, odometry;
  mrpt::math::TTwist2D velocity;
  std::string frame;
  ASSERT_TRUE(nav.getCurrentPoseAndSpeeds(pose, velocity, stamp, odometry, frame));
  EXPECT_EQ(velocity.vx, 0.0);
  EXPECT_EQ(stamp.time_since_epoch().count(), nav.now());
}

}  // namespace
}  // namespace evermap::sim
