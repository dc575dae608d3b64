// Live sensors as a navigation camera (io/live_panorama_source.h): MRPT's
// CCameraSensor over images this test writes, run on the source's own
// thread. Latest() is the newest image of the label only, with pixels of its
// own; the run ends by itself when the sensors end, or on Stop(), with a
// complete recording either way. Nothing asserts timing: waits are bounded
// polls of finished().
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/io/live_panorama_source.h"
#include "evermap/io/rawlog_reader.h"
#include "live_test_inputs.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::ImageDirCameraSection;
using evermap::testing::TempDir;
using testing::TestLiveConfig;
using testing::WriteIndexedImages;
namespace fs = std::filesystem;

// Polls until the source has finished (at most ~60 s).
bool WaitFinished(const LivePanoramaSource& source) {
  for (int i = 0; i < 3000 && !source.finished(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return source.finished();
}

uint64_t RecordedImages(const std::string& rawlog) {
  uint64_t n = 0;
  ReadObservations(
      rawlog, RawlogScanOptions{},
      [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
        if (dynamic_cast<const mrpt::obs::CObservationImage*>(obs.get())) ++n;
      },
      [](uint64_t, const mrpt::obs::CAction&) {});
  return n;
}

TEST(LivePanoramaSource, KeepsTheNewestImageOfTheLabelUntilTheSensorsEnd) {
  TempDir tmp;
  WriteIndexedImages(tmp / "pano", 5);
  WriteIndexedImages(tmp / "other", 7);
  LivePanoramaSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("PANO_CAMERA", "PANO", tmp / "pano", 5, 50) +
                              ImageDirCameraSection("OTHER_CAMERA", "FRONT", tmp / "other", 7, 50)),
      LiveSourceOptions{}, "PANO");
  EXPECT_FALSE(source.Latest()) << "nothing before Start()";
  source.Start();
  EXPECT_THROW(source.Start(), std::logic_error);
  ASSERT_TRUE(WaitFinished(source));
  EXPECT_FALSE(source.failure()) << *source.failure();
  EXPECT_EQ(source.panoramas(), 5u) << "the FRONT images are not panoramas";
  const std::optional<Panorama> latest = source.Latest();
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->sequence, 5u);
  EXPECT_EQ(latest->image->sensorLabel, "PANO");
  EXPECT_EQ(latest->stamp, latest->image->timestamp.time_since_epoch().count());
  ASSERT_EQ(latest->image->image.getWidth(), 32u);
  EXPECT_EQ(*latest->image->image.ptr<uint8_t>(0, 0), 4) << "the last image of the folder";
  // Asking again without a new capture: the same image.
  EXPECT_EQ(source.Latest()->sequence, 5u);
  EXPECT_EQ(source.Latest()->image, latest->image);
  // Everything was recorded, the FRONT camera too.
  EXPECT_EQ(source.source().stats().recorded, 12u);
  EXPECT_EQ(RecordedImages(source.source().recording().rawlog), 12u);
  source.Stop();  // after the end: nothing to do
}

TEST(LivePanoramaSource, StopEndsARunningSourceWithACompleteRecording) {
  TempDir tmp;
  WriteIndexedImages(tmp / "pano", 400);
  LivePanoramaSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("PANO_CAMERA", "PANO", tmp / "pano", 400, 10)),
      LiveSourceOptions{}, "PANO");
  source.Start();
  for (int i = 0; i < 3000 && source.panoramas() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GE(source.panoramas(), 2u);
  source.Stop();
  EXPECT_TRUE(source.finished());
  EXPECT_FALSE(source.failure());
  EXPECT_TRUE(source.source().stats().stopped);
  EXPECT_LT(source.panoramas(), 400u);
  const uint64_t recorded = RecordedImages(source.source().recording().rawlog);
  EXPECT_EQ(recorded, source.source().stats().recorded);
  EXPECT_GE(recorded, source.panoramas());
}

TEST(LivePanoramaSource, TheCallersStopRequestIsHonouredToo) {
  TempDir tmp;
  WriteIndexedImages(tmp / "pano", 400);
  std::atomic<bool> requested{false};
  LiveSourceOptions options;
  options.stop_requested = [&] { return requested.load(); };
  LivePanoramaSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("PANO_CAMERA", "PANO", tmp / "pano", 400, 10)),
      options, "PANO");
  source.Start();
  for (int i = 0; i < 3000 && source.panoramas() < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  requested = true;
  ASSERT_TRUE(WaitFinished(source));
  EXPECT_TRUE(source.source().stats().stopped);
  EXPECT_FALSE(source.failure());
}

TEST(LivePanoramaSource, AConfigurationErrorIsThrownBeforeAnythingRuns) {
  TempDir tmp;
  const auto make = [&] {
    LivePanoramaSource source(
        TestLiveConfig(tmp, "[CAM]\ndriver = CNoSuchSensor\nprocess_rate = 1\n"),
        LiveSourceOptions{}, "PANO");
  };
  EXPECT_THROW(make(), ConfigError);
}

}  // namespace
}  // namespace evermap::io
