// MRPT's CCameraSensor with grabber_type = ffmpeg over the dummy video of
// mrpt-common, through evermap's live plumbing (io/live_source.h): every
// frame of the file arrives, is recorded, and the recording reads back with
// the same count and increasing stamps.
//
// A video file never "ends" for CCameraSensor (at the end of the file it
// only logs "Failed to get frame (temporary error or EOF?)" and goes on), so
// the run is stopped once the sensor is reported stalled or every frame of
// the file has arrived; the frames are counted independently by decoding
// the file with MRPT's CFFMPEG_InputStream.
#include <gtest/gtest.h>

#include <mrpt/hwdrivers/CFFMPEG_InputStream.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationImage.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "evermap/core/ini.h"
#include "evermap/io/live_config.h"
#include "evermap/io/live_source.h"
#include "evermap/io/rawlog_reader.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::TempDir;
namespace fs = std::filesystem;

const fs::path kVideo = evermap::testing::kMrptDatasets / "dummy_video.avi";

size_t FramesInVideo(const fs::path& video) {
  mrpt::hwdrivers::CFFMPEG_InputStream in;
  if (!in.openURL(video.string(), false, false)) return 0;
  size_t frames = 0;
  mrpt::img::CImage frame;
  while (in.retrieveFrame(frame)) ++frames;
  return frames;
}

TEST(LiveFfmpeg, EveryFrameOfTheVideoIsDeliveredAndRecorded) {
  if (!fs::exists(kVideo)) GTEST_SKIP() << kVideo << " is missing (Debian's mrpt-common ships it)";
  const size_t frames = FramesInVideo(kVideo);
  ASSERT_GE(frames, 2u) << "cannot decode " << kVideo;
  RecordProperty("video_frames", static_cast<int>(frames));

  TempDir tmp;
  const std::string text = "[global]\nrawlog_prefix = " + (tmp.path() / "video").string() +
                           "\ntime_between_launches = 0\n\n[VIDEO]\ndriver = CCameraSensor\nprocess_rate = 20\n"
                           "sensorLabel = VIDEO\ngrabber_type = ffmpeg\nffmpeg_url = " + kVideo.string() + "\n";
  std::atomic<bool> stalled{false};
  std::atomic<size_t> delivered{0};
  LiveSourceOptions options;
  options.report = [&](const LiveEvent& e) {
    if (e.kind == LiveEvent::Kind::kStalled) stalled = true;
  };
  options.stop_requested = [&] { return stalled.load() || delivered.load() >= frames; };
  LiveSource source(LiveConfig::FromIni(config::IniFile::FromString(text, "video.ini")), options);

  std::vector<Ticks> stamps;
  source.Run([&](const SourceItem& item) {
    const auto* image = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
    ASSERT_NE(image, nullptr);
    EXPECT_EQ(image->sensorLabel, "VIDEO");
    EXPECT_GT(image->image.getWidth(), 0u);  // the pixels load (external file of the recording)
    stamps.push_back(image->timestamp.time_since_epoch().count());
    ++delivered;
  });

  // Stopping may leave frames recorded but not yet delivered; none is lost.
  const LiveRunStats stats = source.stats();
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(stats.delivered + stats.undelivered, frames);
  EXPECT_EQ(stats.recorded, frames);
  EXPECT_EQ(stats.late, 0u);
  EXPECT_GE(stamps.size(), frames - stats.undelivered);
  const auto sensors = source.Sensors();
  ASSERT_EQ(sensors.size(), 1u);
  EXPECT_EQ(sensors[0].observations, frames);

  std::vector<Ticks> back;
  ReadObservations(source.recording().rawlog, RawlogScanOptions{},
                   [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
                     EXPECT_EQ(obs->sensorLabel, "VIDEO");
                     back.push_back(obs->timestamp.time_since_epoch().count());
                   });
  ASSERT_EQ(back.size(), frames);
  for (size_t i = 1; i < back.size(); ++i) EXPECT_LT(back[i - 1], back[i]) << "frame " << i;
  for (size_t i = 0; i < stamps.size(); ++i) EXPECT_EQ(stamps[i], back[i]) << "frame " << i;
}

}  // namespace
}  // namespace evermap::io
