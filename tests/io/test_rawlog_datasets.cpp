// `ScanRawlog` + `RawlogSummary` on every rawlog Debian's mrpt-common ships
// (real robot data), with the figures each is known to contain; and the
// entry counts cross-checked against MRPT's own rawlog-edit.
#include <gtest/gtest.h>

#include <map>

#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/registerAllClasses.h>

#include "evermap/io/rawlog_scan.h"
#include "evermap/io/rawlog_summary.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::kMrptDatasets;

struct Expected {
  const char* file;
  uint64_t entries;
  RawlogFormat format;
  std::map<std::string, uint64_t> observations;  // class -> count
  std::map<std::string, uint64_t> actions;
  // One sensor to check in detail: label, class, count, image w/h, scan size.
  const char* label;
  const char* sensor_class;
  uint64_t sensor_count;
  uint32_t width, height, scan_size;
};

const Expected kDatasets[] = {
    {"2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog", 449, RawlogFormat::kSensoryFrames,
     {{"CObservation2DRangeScan", 225}}, {{"CActionRobotMovement2D", 224}},
     "", "CObservation2DRangeScan", 225, 0, 0, 361},
    {"tests_rgbd.rawlog", 1, RawlogFormat::kObservations, {{"CObservation3DRangeScan", 1}}, {},
     "OPENNI2", "CObservation3DRangeScan", 1, 640, 480, 273225},
    {"RO-SLAM_demo.rawlog", 200, RawlogFormat::kSensoryFrames, {{"CObservationBeaconRanges", 100}},
     {{"CActionRobotMovement2D", 100}}, "", "CObservationBeaconRanges", 100, 0, 0, 15},
    {"graphslam-engine-demos/action_observations_map/range_030_bearing_015.rawlog", 2920,
     RawlogFormat::kSensoryFrames, {{"CObservation2DRangeScan", 1460}},
     {{"CActionRobotMovement2D", 1460}}, "LASER_SIM", "CObservation2DRangeScan", 1460, 0, 0, 361},
    {"graphslam-engine-demos/action_observations_map/simul.rawlog", 3466,
     RawlogFormat::kSensoryFrames, {{"CObservation2DRangeScan", 1733}},
     {{"CActionRobotMovement2D", 1733}}, "LASER_SIM", "CObservation2DRangeScan", 1733, 0, 0, 361},
    {"kf-slam_6D_demo.rawlog", 1200, RawlogFormat::kSensoryFrames,
     {{"CObservationBearingRange", 600}}, {{"CActionRobotMovement3D", 600}}, "",
     "CObservationBearingRange", 600, 0, 0, 22},
    {"kf-slam_6D_demo_DA.rawlog", 500, RawlogFormat::kSensoryFrames,
     {{"CObservationBearingRange", 250}}, {{"CActionRobotMovement3D", 250}}, "",
     "CObservationBearingRange", 250, 0, 0, 14},
    {"kf-slam_6D_demo_noncentered.rawlog", 1200, RawlogFormat::kSensoryFrames,
     {{"CObservationBearingRange", 600}}, {{"CActionRobotMovement3D", 600}}, "",
     "CObservationBearingRange", 600, 0, 0, 24},
    {"kf-slam_demo.rawlog", 500, RawlogFormat::kSensoryFrames, {{"CObservationBearingRange", 250}},
     {{"CActionRobotMovement2D", 250}}, "", "CObservationBearingRange", 250, 0, 0, 28},
    {"localization_demo.rawlog", 74, RawlogFormat::kSensoryFrames,
     {{"CObservation2DRangeScan", 37}}, {{"CActionRobotMovement2D", 37}}, "",
     "CObservation2DRangeScan", 37, 0, 0, 361},
    {"rot_scan_2d.rawlog", 1, RawlogFormat::kObservations, {{"CObservationRotatingScan", 1}}, {},
     "", "CObservationRotatingScan", 1, 0, 0, 0},
    {"rot_scan_velodyne.rawlog", 1, RawlogFormat::kObservations,
     {{"CObservationRotatingScan", 1}}, {}, "Velodyne1_SCAN", "CObservationRotatingScan", 1, 0, 0,
     0},
    {"test_rtk_path.rawlog", 692, RawlogFormat::kObservations,
     {{"CObservationComment", 1}, {"CObservationGPS", 691}}, {}, "GPS_RTK_REAR",
     "CObservationGPS", 77, 0, 0, 0},
    {"test_velodyne_VLP16.rawlog", 1, RawlogFormat::kObservations,
     {{"CObservationVelodyneScan", 1}}, {}, "Velodyne1_SCAN", "CObservationVelodyneScan", 1, 0, 0,
     75},
    {"uwb_ro-localization_demo.rawlog", 686, RawlogFormat::kSensoryFrames,
     {{"CObservation2DRangeScan", 343}, {"CObservationBeaconRanges", 339}},
     {{"CActionRobotMovement2D", 343}}, "", "CObservationBeaconRanges", 339, 0, 0, 3},
};

class MrptDataset : public ::testing::TestWithParam<Expected> {};

TEST_P(MrptDataset, ReportsTheKnownContents) {
  const Expected& x = GetParam();
  const auto path = kMrptDatasets / x.file;
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " (install mrpt-common)";
  RawlogSummary summary;
  uint64_t last_end = 0;
  const ScanOutcome outcome = ScanRawlog(path.string(), {}, [&](const EntryInfo& e) {
    EXPECT_EQ(e.begin_offset, last_end) << "entries must tile the stream";
    last_end = e.end_offset;
    summary.Add(e);
  });
  ASSERT_EQ(outcome.status, ScanStatus::kClean) << outcome.message;
  EXPECT_EQ(outcome.entries, x.entries);
  EXPECT_EQ(summary.entries(), x.entries);
  EXPECT_EQ(outcome.stream_bytes, last_end);
  EXPECT_EQ(outcome.file_bytes, std::filesystem::file_size(path));
  EXPECT_EQ(summary.format(), x.format);
  EXPECT_EQ(summary.observation_classes(), x.observations);
  EXPECT_EQ(summary.action_classes(), x.actions);

  bool found = false;
  for (const SensorStats& s : summary.sensors()) {
    if (s.label != x.label || s.class_name != x.sensor_class) continue;
    found = true;
    EXPECT_EQ(s.count, x.sensor_count);
    if (x.width > 0) {
      ASSERT_EQ(s.image_sizes.size(), 1u);
      EXPECT_EQ(s.image_sizes.begin()->first, std::make_pair(x.width, x.height));
    }
    EXPECT_EQ(s.max_scan_size, x.scan_size);
  }
  EXPECT_TRUE(found) << "sensor '" << x.label << "' " << x.sensor_class;
}

INSTANTIATE_TEST_SUITE_P(All, MrptDataset, ::testing::ValuesIn(kDatasets),
                         [](const auto& info) {
                           std::string name = std::filesystem::path(info.param.file).stem();
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(MrptDataset, EveryShippedRawlogIsInTheTable) {
  ASSERT_TRUE(std::filesystem::exists(kMrptDatasets)) << "install mrpt-common";
  size_t count = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kMrptDatasets)) {
    if (e.path().extension() != ".rawlog") continue;
    ++count;
    const auto rel = std::filesystem::relative(e.path(), kMrptDatasets).string();
    bool listed = false;
    for (const Expected& x : kDatasets) listed = listed || rel == x.file;
    EXPECT_TRUE(listed) << rel << " has no expected figures";
  }
  EXPECT_EQ(count, std::size(kDatasets));
}

TEST(MrptDataset, TelecomLoopTimesMatchTheRecording) {
  // rawlog-edit --info counts 224 scans for this sensor (from
  // 09:03:45.97); MRPT's CRawlog and evermap see all 225, from 09:03:45.71.
  RawlogSummary summary;
  ScanRawlog((kMrptDatasets / kDatasets[0].file).string(), {},
             [&](const EntryInfo& e) { summary.Add(e); });
  const auto [first, last] = summary.time_span();
  EXPECT_EQ(FormatIsoUtc(first).substr(0, 22), "2006-01-21T09:03:45.71");
  EXPECT_EQ(FormatIsoUtc(last).substr(0, 22), "2006-01-21T09:04:44.78");
  const SensorStats laser = summary.sensors().at(0);
  EXPECT_NEAR(laser.rate_hz(), 3.792, 0.001);
}

// Cross-check with MRPT's own loader, which is trustworthy on clean files.
// (rawlog-edit --info reports one object fewer for 8 of these 15 files.)
TEST(MrptDataset, EntryCountsAgreeWithMrptsLoader) {
  mrpt::obs::registerAllClasses_mrpt_obs();
  for (const Expected& x : kDatasets) {
    mrpt::obs::CRawlog rawlog;
    ASSERT_TRUE(rawlog.loadFromRawLogFile((kMrptDatasets / x.file).string())) << x.file;
    // CRawlog keeps CObservationComment entries as text, not as entries.
    const auto comments = x.observations.count("CObservationComment")
                              ? x.observations.at("CObservationComment")
                              : 0;
    EXPECT_EQ(rawlog.size() + comments, x.entries) << x.file;
  }
}

}  // namespace
}  // namespace evermap::io
