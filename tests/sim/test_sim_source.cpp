// The simulator as an observation source: as recorded, what it streams
// in-process is byte for byte what the same recording gives when written to
// a rawlog and read back, odometry and ground-truth side channel included;
// as rendered, only the colour images (the panorama, the RGB-D intensity)
// differ, by JPEG noise.
#include <gtest/gtest.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/serialization/CArchive.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "evermap/io/rawlog_source.h"
#include "evermap/io/rawlog_writer.h"
#include "evermap/sim/sim_source.h"
#include "evermap/sim/world.h"
#include "test_files.h"

namespace evermap::sim {
namespace {

struct Streamed {
  std::vector<std::vector<uint8_t>> items;  // serialised observations
  std::vector<cv::Mat> images;              // pixels of the camera images
  std::vector<cv::Mat> depths;              // range images of the RGB-D frames
  std::vector<std::optional<Pose2D>> odometry;
  std::vector<std::string> truth_labels;
  io::SourceStats stats;
};

std::vector<uint8_t> Bytes(const mrpt::obs::CObservation& o) {
  mrpt::io::CMemoryStream stream;
  auto archive = mrpt::serialization::archiveFrom(stream);
  archive << o;
  const auto* p = static_cast<const uint8_t*>(stream.getRawBufferData());
  return {p, p + stream.getTotalBytesCount()};
}

Streamed Stream(io::ObservationSource& source) {
  Streamed s;
  s.stats = source.Run(
      [&](const io::SourceItem& item) {
        const auto* img = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
        s.items.push_back(img ? std::vector<uint8_t>{} : Bytes(*item.observation));
        s.images.push_back(img ? img->image.asCvMatRef().clone() : cv::Mat());
        const auto* rgbd = dynamic_cast<const mrpt::obs::CObservation3DRangeScan*>(item.observation);
        cv::Mat depth;
        if (rgbd) {
          depth = cv::Mat(static_cast<int>(rgbd->rangeImage.rows()), static_cast<int>(rgbd->rangeImage.cols()), CV_16U);
          for (int r = 0; r < depth.rows; ++r)
            for (int c = 0; c < depth.cols; ++c) depth.at<uint16_t>(r, c) = rgbd->rangeImage(r, c);
        }
        s.depths.push_back(depth);
        s.odometry.push_back(item.odometry);
      },
      [&](const io::GroundTruthItem& truth) { s.truth_labels.push_back(truth.observation->sensorLabel); });
  return s;
}

class RawlogSink : public ObservationSink {
 public:
  explicit RawlogSink(io::RawlogWriter& w) : w_(w) {}
  void Add(const mrpt::obs::CObservation& o) override { w_.Write(o); }

 private:
  io::RawlogWriter& w_;
};

class SimulatorSourceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    world_ = new World(World::Load((evermap::testing::SourceDir() / "ini/worlds/office.ini").string()));
    options_.patrol_period_min = 720;  // two rounds: 16 visits
    const evermap::testing::TempDir dir;
    io::RawlogWriter writer((dir / "patrol.rawlog").string());
    RawlogSink sink(writer);
    Record(*world_, RigOptions{}, options_, kRequest, sink);
    writer.Commit();
    io::RawlogSource file((dir / "patrol.rawlog").string());
    read_ = new Streamed(Stream(file));
  }
  static void TearDownTestSuite() {
    delete read_;
    delete world_;
  }
  static Streamed Live(SimulatorSource::Fidelity fidelity) {
    SimulatorSource source(*world_, RigOptions{}, options_, kRequest, {}, fidelity);
    EXPECT_EQ(source.Name(), "simulator (" + world_->name() + ", patrol)");
    Streamed s = Stream(source);
    EXPECT_EQ(source.summary().runs, 16);
    return s;
  }

  static inline const RecordRequest kRequest{Scenario::kPatrol, ParseIsoUtc("2026-11-03T06:00"), 1};
  static inline World* world_ = nullptr;
  static inline RecordOptions options_;
  static inline Streamed* read_ = nullptr;
};

TEST_F(SimulatorSourceTest, AsRecordedStreamsWhatTheRawlogReadsBack) {
  const Streamed live = Live(SimulatorSource::Fidelity::kAsRecorded);
  // Per visit: odometry, sonar, panorama, RGB-D reach the pipelines; the true
  // pose and the place name only the side channel.
  EXPECT_EQ(live.stats.items, 16u * 4u);
  EXPECT_EQ(live.stats.ground_truth, 16u * 2u);
  EXPECT_EQ(live.stats.used, io::OdometryPolicy::kObservations);
  ASSERT_EQ(live.items.size(), read_->items.size());
  int images = 0;
  for (size_t i = 0; i < live.items.size(); ++i) {
    ASSERT_EQ(live.items[i], read_->items[i]) << "item " << i;
    ASSERT_EQ(live.images[i].empty(), read_->images[i].empty()) << "item " << i;
    if (!live.images[i].empty()) {
      ++images;
      EXPECT_EQ(cv::norm(live.images[i], read_->images[i], cv::NORM_INF), 0.0) << "item " << i;
    }
    ASSERT_EQ(live.odometry[i].has_value(), read_->odometry[i].has_value()) << "item " << i;
    if (live.odometry[i]) {
      EXPECT_EQ(*live.odometry[i], *read_->odometry[i]) << "item " << i;
    }
  }
  EXPECT_EQ(images, 16);
  // MRPT does not serialise a comment's label: the place names arrive
  // unlabelled either way, and still only on the side channel.
  EXPECT_EQ(live.truth_labels, read_->truth_labels);
  ASSERT_GE(live.truth_labels.size(), 2u);
  EXPECT_EQ(live.truth_labels[0], "GROUND_TRUTH");
  EXPECT_EQ(live.truth_labels[1], "");
}

TEST_F(SimulatorSourceTest, AsRenderedDiffersOnlyByTheImageCompression) {
  const Streamed live = Live(SimulatorSource::Fidelity::kRendered);
  ASSERT_EQ(live.items.size(), read_->items.size());
  // Rendered, the place comments keep their label.
  ASSERT_GE(live.truth_labels.size(), 2u);
  EXPECT_EQ(live.truth_labels[1], "GROUND_TRUTH_PLACE");
  for (size_t i = 0; i < live.items.size(); ++i) {
    if (!live.depths[i].empty()) {  // RGB-D: the depth is exact, the intensity JPEG'd
      EXPECT_EQ(cv::norm(live.depths[i], read_->depths[i], cv::NORM_INF), 0.0) << "item " << i;
      continue;
    }
    ASSERT_EQ(live.items[i], read_->items[i]) << "item " << i;
    if (live.images[i].empty()) continue;
    ASSERT_EQ(live.images[i].size(), read_->images[i].size());
    const double mean_abs = cv::norm(live.images[i], read_->images[i], cv::NORM_L1) /
                            static_cast<double>(live.images[i].total() * live.images[i].channels());
    EXPECT_GT(mean_abs, 0.0) << "item " << i;  // JPEG changed some pixels
    EXPECT_LT(mean_abs, 4.0) << "item " << i;  // by little (quality 90)
  }
}

}  // namespace
}  // namespace evermap::sim
