// The same teach run as odometry observations (the simulator's form) and as
// action increments (the action / sensory-frame form of most MRPT datasets)
// gives the same keyframes and the same map: the observation source composes
// both the same way (io/observation_source.h).
#include <gtest/gtest.h>

#include "evermap/io/rawlog_source.h"
#include "evermap/map/keyframe_reader.h"
#include "evermap/map/teach.h"
#include "rawlog_forms.h"
#include "test_files.h"

namespace evermap::map {
namespace {

KeyframeRead Read(const std::filesystem::path& path) {
  io::RawlogSource source(path.string());
  return ReadKeyframes(source, KeyframeReadOptions{});
}

TEST(SourceForms, ActionsAndObservationsGiveTheSameMap) {
  const evermap::testing::TempDir dir;
  const auto observations = evermap::testing::SourceDir() / "rawlogs/teach.rawlog";
  const auto actions = dir / "teach_actions.rawlog";
  ASSERT_GT(evermap::testing::WriteAsActionRawlog(observations, actions), 68u);

  const KeyframeRead a = Read(observations);
  const KeyframeRead b = Read(actions);
  ASSERT_EQ(a.keyframes.size(), 68u);
  ASSERT_EQ(b.keyframes.size(), a.keyframes.size());
  EXPECT_EQ(b.without_odometry, a.without_odometry);
  for (size_t i = 0; i < a.keyframes.size(); ++i) {
    EXPECT_EQ(b.keyframes[i].stamp, a.keyframes[i].stamp) << i;
    EXPECT_NEAR(b.keyframes[i].odometry.x, a.keyframes[i].odometry.x, 1e-9) << i;
    EXPECT_NEAR(b.keyframes[i].odometry.y, a.keyframes[i].odometry.y, 1e-9) << i;
    EXPECT_NEAR(WrapToPi(b.keyframes[i].odometry.yaw - a.keyframes[i].odometry.yaw), 0.0, 1e-9) << i;
    EXPECT_EQ(b.keyframes[i].view.size(), a.keyframes[i].view.size()) << i;
  }

  const TeachResult ta = Teach(a.keyframes, PipelineOptions{});
  const TeachResult tb = Teach(b.keyframes, PipelineOptions{});
  EXPECT_EQ(tb.report.node_keyframes, ta.report.node_keyframes);
  EXPECT_EQ(tb.report.odometry_edges, ta.report.odometry_edges);
  EXPECT_EQ(tb.report.visual_edges, ta.report.visual_edges);
  ASSERT_EQ(tb.map.graph.poses.size(), ta.map.graph.poses.size());
  ASSERT_GE(ta.map.graph.poses.size(), 8u);
  for (const auto& [id, pose] : ta.map.graph.poses) {
    const Pose2D& other = tb.map.graph.poses.at(id);
    EXPECT_NEAR(other.x, pose.x, 1e-6) << "node " << id;
    EXPECT_NEAR(other.y, pose.y, 1e-6) << "node " << id;
    EXPECT_NEAR(WrapToPi(other.yaw - pose.yaw), 0.0, 1e-6) << "node " << id;
  }
}

}  // namespace
}  // namespace evermap::map
