// Real sensor data from mrpt-common: a Kinect frame and the Telecom Faculty
// laser loop (the exports of a place map: tests/export/test_temporal_export.cpp).
#include <gtest/gtest.h>

#include "evermap/core/error.h"
#include "evermap/temporal/map_builder.h"
#include "evermap/temporal/place_measures.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/temporal/range_frames.h"
#include "test_files.h"

namespace evermap::temporal {
namespace {

using evermap::testing::kMrptDatasets;

PlaceMap KinectMap(double resolution_m) {
  OctreeOptions o;
  o.resolution_m = resolution_m;
  o.max_range_m = 6.0;
  PlaceMapBuilder b({"kinect", {}}, o);
  io::RawlogSource source((kMrptDatasets / "tests_rgbd.rawlog").string());
  uint64_t n = ReadRangeFrames(source, {}, [&](const RangeFrame& f) {
    const Cloud pts = f.PointsOnRobot();
    b.Insert(f.stamp, f.sensor_on_robot.translation().cast<float>(), pts);
  });
  EXPECT_GE(n, 1u);
  return b.Finish();
}

TEST(RealData, KinectFrameGivesPlausibleCounts) {
  for (double res : {0.05, 1.0}) {
    const PlaceMap m = KinectMap(res);
    const CellCounts c = CountCells(m.PredictAll(0.0, 0));
    SCOPED_TRACE(res);
    // One frame: every cell is static, occupied cells form surfaces, free
    // cells fill the viewing frustum in front of them.
    EXPECT_EQ(m.cells().dynamic_count(), 0u);
    EXPECT_EQ(c.occupied + c.free, m.cell_count());
    if (res == 0.05) {
      EXPECT_GT(c.occupied, 500u);
      EXPECT_LT(c.occupied, 20000u);
      EXPECT_GT(c.free, 3 * c.occupied);
    } else {
      EXPECT_GT(c.occupied, 3u);
      EXPECT_GT(c.free, 3u);
      EXPECT_LT(m.cell_count(), 400u);
    }
  }
}

TEST(RealData, TelecomLaserLoopGivesPlausibleCounts) {
  OctreeOptions o;
  o.resolution_m = 0.2;
  o.max_range_m = 10.0;
  PlaceMapBuilder b({"telecom", {}}, o);
  // The first 60 action / sensory-frame pairs.
  io::RawlogSource source((kMrptDatasets / "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog").string(), {},
                          120);
  int frames = 0;
  ReadRangeFrames(source, {}, [&](const RangeFrame& f) {
                    if (!f.odometry) return;  // before the first odometry increment
                    const Pose2D pose = *f.odometry;
                    const Cloud pts = TransformCloud(f.PointsOnRobot(), pose);
                    const Eigen::Vector3f origin = (ToIsometry(pose) * f.sensor_on_robot.translation()).cast<float>();
                    b.Insert(f.stamp, origin, pts);
                    ++frames;
                  });
  EXPECT_GE(frames, 30);
  const PlaceMap m = b.Finish();
  const CellCounts c = CountCells(m.PredictAll(ToUnixSeconds(m.stats().last), 0));
  // A corridor seen by a planar laser: one layer of cells, walls occupied,
  // the floor plan between them free.
  EXPECT_GT(c.occupied, 200u);
  EXPECT_GT(c.free, 2 * c.occupied);
  EXPECT_LT(c.occupied + c.free, 200000u);
  const std::vector<uint64_t> keys = m.CellKeys();
  const uint64_t z0 = keys.front() >> 32;
  for (uint64_t k : keys) ASSERT_EQ(k >> 32, z0);  // a 2D scan stays in its plane
}

TEST(RealData, TruncatedRawlogIsADataError) {
  const evermap::testing::TempDir dir;
  const auto bytes = evermap::testing::ReadBytes(kMrptDatasets / "tests_rgbd.rawlog");
  std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2));
  evermap::testing::WriteBytes(dir / "cut.rawlog", cut);
  io::RawlogSource source((dir / "cut.rawlog").string());
  EXPECT_THROW(ReadRangeFrames(source, {}, [](const RangeFrame&) {}), DataError);
}

}  // namespace
}  // namespace evermap::temporal
