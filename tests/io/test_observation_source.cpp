// ObservationSource over rawlogs: one odometry policy for odometry
// observations and action increments, ground truth kept on its side channel,
// and a damaged file refused before anything is delivered.
#include <gtest/gtest.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cmath>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_source.h"
#include "evermap/io/rawlog_writer.h"
#include "rawlog_forms.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::TempDir;

mrpt::Clock::time_point At(double s) {
  return mrpt::Clock::time_point(mrpt::Clock::duration(static_cast<int64_t>(s * 1e7) + 1));
}

// The odometry poses of the synthetic run, in order.
const std::vector<Pose2D> kPoses = {{1.0, 0.0, 0.0}, {2.0, 0.5, 1.2}, {1.5, 2.0, 3.0}, {-0.5, 1.0, -2.5}};

// A plain-observation run: per step the true pose and place (ground truth),
// odometry, then a laser scan.
void WriteObservationRun(const std::filesystem::path& path) {
  RawlogWriter w(path.string());
  for (size_t i = 0; i < kPoses.size(); ++i) {
    mrpt::obs::CObservationRobotPose truth;
    truth.sensorLabel = "GROUND_TRUTH";
    truth.timestamp = At(static_cast<double>(i));
    w.Write(truth);
    mrpt::obs::CObservationComment place;
    place.sensorLabel = "GROUND_TRUTH_PLACE";
    place.text = "place" + std::to_string(i);
    place.timestamp = At(static_cast<double>(i));
    w.Write(place);
    mrpt::obs::CObservationOdometry odo;
    odo.sensorLabel = "ODOMETRY";
    odo.timestamp = At(static_cast<double>(i) + 0.1);
    odo.odometry = mrpt::poses::CPose2D(kPoses[i].x, kPoses[i].y, kPoses[i].yaw);
    w.Write(odo);
    mrpt::obs::CObservation2DRangeScan scan;
    scan.sensorLabel = "LASER";
    scan.timestamp = At(static_cast<double>(i) + 0.2);
    scan.resizeScanAndAssign(3, 1.0f, true);
    w.Write(scan);
  }
  w.Commit();
}

struct Seen {
  std::vector<std::optional<Pose2D>> scan_odometry;
  std::vector<std::string> odometry_labels;
  std::vector<std::string> truth_classes;
  SourceStats stats;
};

Seen Stream(ObservationSource& source) {
  Seen seen;
  seen.stats = source.Run(
      [&](const SourceItem& item) {
        EXPECT_FALSE(IsGroundTruth(*item.observation));
        if (dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(item.observation)) {
          seen.scan_odometry.push_back(item.odometry);
        } else if (dynamic_cast<const mrpt::obs::CObservationOdometry*>(item.observation)) {
          seen.odometry_labels.push_back(item.observation->sensorLabel);
        }
      },
      [&](const GroundTruthItem& truth) {
        seen.truth_classes.push_back(truth.observation->GetRuntimeClass()->className);
      });
  return seen;
}

void ExpectPose(const std::optional<Pose2D>& got, const Pose2D& want) {
  ASSERT_TRUE(got.has_value());
  EXPECT_NEAR(got->x, want.x, 1e-12);
  EXPECT_NEAR(got->y, want.y, 1e-12);
  EXPECT_NEAR(WrapToPi(got->yaw - want.yaw), 0.0, 1e-12);
}

TEST(ObservationSource, OdometryObservationsGiveTheLatestPose) {
  TempDir dir;
  WriteObservationRun(dir / "run.rawlog");
  RawlogSource source((dir / "run.rawlog").string());
  const Seen seen = Stream(source);
  ASSERT_EQ(seen.scan_odometry.size(), kPoses.size());
  for (size_t i = 0; i < kPoses.size(); ++i) ExpectPose(seen.scan_odometry[i], kPoses[i]);
  EXPECT_EQ(seen.stats.used, OdometryPolicy::kObservations);
  EXPECT_EQ(seen.stats.odometry, kPoses.size());
  EXPECT_EQ(seen.stats.odometry_ignored, 0u);
  EXPECT_EQ(seen.stats.items, 2 * kPoses.size());  // odometry + scan per step
}

TEST(ObservationSource, GroundTruthGoesOnlyToTheSideChannel) {
  TempDir dir;
  WriteObservationRun(dir / "run.rawlog");
  RawlogSource source((dir / "run.rawlog").string());
  const Seen seen = Stream(source);
  // The pose keeps its label in the file; the comment arrives unlabelled.
  ASSERT_EQ(seen.truth_classes.size(), 2 * kPoses.size());
  EXPECT_EQ(seen.stats.ground_truth, 2 * kPoses.size());
  EXPECT_EQ(seen.truth_classes[0], "mrpt::obs::CObservationRobotPose");
  EXPECT_EQ(seen.truth_classes[1], "mrpt::obs::CObservationComment");
  // Without a ground-truth visitor they are dropped, not delivered.
  uint64_t items = 0;
  const SourceStats stats = source.Run([&](const SourceItem&) { ++items; });
  EXPECT_EQ(items, 2 * kPoses.size());
  EXPECT_EQ(stats.ground_truth, 2 * kPoses.size());
}

TEST(ObservationSource, ActionIncrementsAreComposedToTheSamePoses) {
  TempDir dir;
  WriteObservationRun(dir / "run.rawlog");
  ASSERT_EQ(evermap::testing::WriteAsActionRawlog(dir / "run.rawlog", dir / "actions.rawlog"), kPoses.size());
  RawlogSource source((dir / "actions.rawlog").string());
  const Seen seen = Stream(source);
  ASSERT_EQ(seen.scan_odometry.size(), kPoses.size());
  for (size_t i = 0; i < kPoses.size(); ++i) ExpectPose(seen.scan_odometry[i], kPoses[i]);
  EXPECT_EQ(seen.stats.used, OdometryPolicy::kActions);
  EXPECT_EQ(seen.odometry_labels, std::vector<std::string>(kPoses.size(), "ODOMETRY"));
  EXPECT_EQ(seen.truth_classes.size(), 2 * kPoses.size());
}

// A run carrying both kinds: an action (+1 m) then an odometry observation
// at (5, 5), then a scan.
void WriteMixedRun(const std::filesystem::path& path) {
  RawlogWriter w(path.string());
  mrpt::obs::CActionRobotMovement2D move;
  move.computeFromOdometry(mrpt::poses::CPose2D(1.0, 0.0, 0.0),
                           mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
  mrpt::obs::CActionCollection actions;
  actions.insert(move);
  w.Write(actions);
  mrpt::obs::CSensoryFrame frame;
  auto odo = std::make_shared<mrpt::obs::CObservationOdometry>();
  odo->odometry = mrpt::poses::CPose2D(5.0, 5.0, 0.0);
  frame.push_back(odo);
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->sensorLabel = "LASER";
  frame.push_back(scan);
  w.Write(frame);
  w.Commit();
}

TEST(ObservationSource, AutoTakesTheFirstKindAndIgnoresTheOther) {
  TempDir dir;
  WriteMixedRun(dir / "mixed.rawlog");
  RawlogSource source((dir / "mixed.rawlog").string());
  Seen seen = Stream(source);
  ASSERT_EQ(seen.scan_odometry.size(), 1u);
  ExpectPose(seen.scan_odometry[0], {1.0, 0.0, 0.0});
  EXPECT_EQ(seen.stats.used, OdometryPolicy::kActions);
  EXPECT_EQ(seen.stats.odometry_ignored, 1u);

  source.set_odometry_policy(OdometryPolicy::kObservations);
  seen = Stream(source);
  ASSERT_EQ(seen.scan_odometry.size(), 1u);
  ExpectPose(seen.scan_odometry[0], {5.0, 5.0, 0.0});
  EXPECT_EQ(seen.stats.odometry_ignored, 1u);
}

TEST(ObservationSource, PolicyNamesRoundTrip) {
  for (const OdometryPolicy p : {OdometryPolicy::kAuto, OdometryPolicy::kObservations, OdometryPolicy::kActions}) {
    EXPECT_EQ(ParseOdometryPolicy(OdometryPolicyName(p)), p);
  }
  EXPECT_FALSE(ParseOdometryPolicy("odometry").has_value());
  EXPECT_FALSE(ParseOdometryPolicy("").has_value());
}

TEST(ObservationSource, ATruncatedRawlogDeliversNothing) {
  TempDir dir;
  WriteObservationRun(dir / "run.rawlog");
  auto bytes = evermap::testing::ReadUncompressed(dir / "run.rawlog");
  bytes.resize(bytes.size() - 7);
  evermap::testing::WriteBytes(dir / "cut.rawlog", bytes);
  RawlogSource source((dir / "cut.rawlog").string());
  int calls = 0;
  try {
    source.Run([&](const SourceItem&) { ++calls; }, [&](const GroundTruthItem&) { ++calls; });
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.rawlog"), std::string::npos) << e.what();
  }
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(source.Name(), (dir / "cut.rawlog").string());
}

}  // namespace
}  // namespace evermap::io
