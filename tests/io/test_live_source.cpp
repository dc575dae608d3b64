// Live operation through MRPT's hardware drivers without hardware:
// CCameraSensor with grabber_type = image_dir over images this test writes
// (io/live_source.h, live_merger.h). Rates are high so the runs are short;
// nothing asserts timing.
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/serialization/CSerializable.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "error_messages.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/io/live_merger.h"
#include "evermap/io/live_source.h"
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

struct Seen {
  std::vector<std::string> labels;
  std::vector<Ticks> stamps;
};

Seen RunAll(LiveSource& source) {
  Seen seen;
  source.Run([&](const SourceItem& item) {
    seen.labels.push_back(item.observation->sensorLabel);
    seen.stamps.push_back(item.observation->timestamp.time_since_epoch().count());
  });
  return seen;
}

Seen ReadBack(const std::string& path) {
  Seen seen;
  ReadObservations(
      path, RawlogScanOptions{},
      [&](uint64_t, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
        seen.labels.push_back(obs->sensorLabel);
        seen.stamps.push_back(obs->timestamp.time_since_epoch().count());
      },
      [](uint64_t, const mrpt::obs::CAction&) {});
  return seen;
}

TEST(LiveSource, ImageDirCameraStreamsRecordsAndEnds) {
  TempDir tmp;
  WriteIndexedImages(tmp / "images", 6);
  std::vector<LiveEvent> events;
  LiveSourceOptions options;
  options.report = [&](const LiveEvent& e) { events.push_back(e); };
  LiveSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("CAM", "PANO", tmp / "images", 6, 50)), options);

  // rawlog-grabber's names, decided at construction.
  const std::string rawlog = source.recording().rawlog;
  // '0' in the template stands for any digit.
  const std::string name = fs::path(rawlog).filename().string();
  const std::string form = "run_0000-00-00_00h00m00s.rawlog";
  bool matches = name.size() == form.size();
  for (size_t i = 0; matches && i < form.size(); ++i) {
    matches = form[i] == '0' ? std::isdigit(static_cast<unsigned char>(name[i])) != 0
                             : name[i] == form[i];
  }
  EXPECT_TRUE(matches) << rawlog;
  EXPECT_EQ(fs::path(source.recording().images_dir).filename().string(),
            fs::path(rawlog).stem().string() + "_Images");

  const Seen seen = RunAll(source);
  ASSERT_EQ(seen.labels.size(), 6u);
  for (const std::string& l : seen.labels) EXPECT_EQ(l, "PANO");
  EXPECT_TRUE(std::is_sorted(seen.stamps.begin(), seen.stamps.end()));

  const auto sensors = source.Sensors();
  ASSERT_EQ(sensors.size(), 1u);
  EXPECT_EQ(sensors[0].state, LiveSensorStatus::State::kEnded);
  EXPECT_EQ(sensors[0].observations, 6u);
  EXPECT_EQ(sensors[0].end_reason, "Reached end index.");
  EXPECT_EQ(sensors[0].label, "PANO");
  const LiveRunStats stats = source.stats();
  EXPECT_FALSE(stats.stopped);
  EXPECT_EQ(stats.delivered, 6u);
  EXPECT_EQ(stats.recorded, 6u);
  EXPECT_EQ(stats.undelivered, 0u);

  bool started = false, ended = false;
  for (const LiveEvent& e : events) {
    started |= e.kind == LiveEvent::Kind::kStarted;
    if (e.kind == LiveEvent::Kind::kEnded) {
      ended = true;
      EXPECT_NE(e.text.find("sensor [CAM] (CCameraSensor, label PANO) ended after 6 observations: "
                            "Reached end index."),
                std::string::npos)
          << e.text;
    }
  }
  EXPECT_TRUE(started);
  EXPECT_TRUE(ended);

  // The recording: the same observations in the same order, images saved
  // beside it as rawlog-grabber saves them.
  const Seen back = ReadBack(rawlog);
  EXPECT_EQ(back.labels, seen.labels);
  EXPECT_EQ(back.stamps, seen.stamps);
  ASSERT_TRUE(fs::is_directory(source.recording().images_dir));
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(source.recording().images_dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 6u);
}

TEST(LiveSource, TwoSensorsMergeInTimeOrderAndOneFailingDoesNotStopTheOther) {
  TempDir tmp;
  WriteIndexedImages(tmp / "a", 5);
  WriteIndexedImages(tmp / "b", 4);
  std::vector<LiveEvent> events;
  LiveSourceOptions options;
  options.report = [&](const LiveEvent& e) { events.push_back(e); };
  LiveSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("A", "CAM_A", tmp / "a", 5, 50) +
                              ImageDirCameraSection("B", "CAM_B", tmp / "b", 4, 40) +
                              ImageDirCameraSection("BROKEN", "CAM_X", tmp / "missing", 3, 50)),
      options);
  const Seen seen = RunAll(source);
  EXPECT_EQ(std::count(seen.labels.begin(), seen.labels.end(), "CAM_A"), 5);
  EXPECT_EQ(std::count(seen.labels.begin(), seen.labels.end(), "CAM_B"), 4);
  EXPECT_EQ(std::count(seen.labels.begin(), seen.labels.end(), "CAM_X"), 0);
  EXPECT_EQ(source.stats().late, 0u);
  EXPECT_TRUE(std::is_sorted(seen.stamps.begin(), seen.stamps.end()));
  const auto sensors = source.Sensors();
  ASSERT_EQ(sensors.size(), 3u);
  EXPECT_EQ(sensors[2].observations, 0u);
  EXPECT_NE(sensors[2].end_reason.find("Error reading images from directory"), std::string::npos)
      << sensors[2].end_reason;
  bool broken_reported = false;
  for (const LiveEvent& e : events) {
    broken_reported |= e.kind == LiveEvent::Kind::kEnded && e.sensor == 2 &&
                       e.text.find("sensor [BROKEN]") != std::string::npos;
  }
  EXPECT_TRUE(broken_reported);
  const Seen back = ReadBack(source.recording().rawlog);
  EXPECT_EQ(back.stamps, seen.stamps);
  EXPECT_EQ(back.labels, seen.labels);
}

TEST(LiveSource, ASensorThatStopsDeliveringIsReportedAndResumes) {
  // 100 Hz with grab_decimation = 150: one frame kept out of 150, so the
  // sensor runs but delivers nothing for 1.5 s (more than its 1 s limit).
  TempDir tmp;
  WriteIndexedImages(tmp / "images", 300);
  std::vector<LiveEvent> events;
  LiveSourceOptions options;
  options.report = [&](const LiveEvent& e) { events.push_back(e); };
  LiveSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("SLOW", "PANO", tmp / "images", 300, 100) +
                              "grab_decimation = 150\n"),
      options);
  const Seen seen = RunAll(source);
  EXPECT_EQ(seen.labels.size(), 2u);
  int stalled = 0, resumed = 0;
  for (const LiveEvent& e : events) {
    if (e.kind == LiveEvent::Kind::kStalled) {
      ++stalled;
      EXPECT_NE(
          e.text.find("sensor [SLOW] (CCameraSensor, label PANO) has delivered nothing since "),
          std::string::npos)
          << e.text;
    }
    resumed += e.kind == LiveEvent::Kind::kResumed;
  }
  EXPECT_GE(stalled, 1);
  EXPECT_GE(resumed, 1);
}

TEST(LiveSource, StopClosesTheSensorsAndLeavesAValidRawlog) {
  TempDir tmp;
  WriteIndexedImages(tmp / "images", 200);
  LiveSourceOptions options;
  size_t delivered = 0;
  options.stop_requested = [&] { return delivered >= 3; };
  LiveSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("CAM", "PANO", tmp / "images", 200, 20)), options);
  source.Run([&](const SourceItem&) { ++delivered; });
  const LiveRunStats stats = source.stats();
  EXPECT_TRUE(stats.stopped);
  EXPECT_EQ(stats.delivered, 3u);
  EXPECT_LT(stats.recorded, 200u);
  EXPECT_GE(stats.recorded, stats.delivered);
  EXPECT_EQ(source.Sensors()[0].end_reason, "stopped");
  EXPECT_EQ(source.Sensors()[0].state, LiveSensorStatus::State::kEnded);
  EXPECT_EQ(ReadBack(source.recording().rawlog).labels.size(), stats.recorded);
}

TEST(LiveSource, VisitorExceptionStopsEverythingAndKeepsTheRecording) {
  TempDir tmp;
  WriteIndexedImages(tmp / "images", 100);
  LiveSource source(
      TestLiveConfig(tmp, ImageDirCameraSection("CAM", "PANO", tmp / "images", 100, 20)), {});
  EXPECT_THROW(source.Run([](const SourceItem&) { throw DataError("visitor failed"); }), DataError);
  EXPECT_GE(ReadBack(source.recording().rawlog).labels.size(), 1u);
}

TEST(LiveSource, UnknownDriverNamesTheSectionAndTheRegisteredClasses) {
  TempDir tmp;
  const std::string e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(TestLiveConfig(tmp, "[LIDAR]\ndriver = CCameraSensr\nprocess_rate = 5\n"), {});
  });
  EXPECT_NE(e.find("live.ini [LIDAR] driver = \"CCameraSensr\": no such mrpt::hwdrivers class"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("did you mean CCameraSensor?"), std::string::npos) << e;
  EXPECT_NE(e.find("registered classes: "), std::string::npos) << e;
  EXPECT_NE(e.find("CHokuyoURG"), std::string::npos) << e;
  const auto classes = RegisteredLiveDrivers();
  EXPECT_TRUE(std::is_sorted(classes.begin(), classes.end()));
  EXPECT_NE(std::find(classes.begin(), classes.end(), "CCameraSensor"), classes.end());
}

TEST(LiveSource, UnknownDriverKeyIsAnError) {
  TempDir tmp;
  // left_filename_format is what CCameraSensor.h documents; 2.5.8 reads left_format.
  const std::string e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(
        TestLiveConfig(tmp,
                       "[CAM]\ndriver = CCameraSensor\nprocess_rate = 5\ngrabber_type = image_dir\n"
                       "left_filename_format = x_%04d.png\n"),
        {});
  });
  EXPECT_NE(e.find("live.ini [CAM] left_filename_format: not a key of driver CCameraSensor"),
            std::string::npos)
      << e;
  const std::string typo = evermap::testing::ConfigErrorOf([&] {
    LiveSource(
        TestLiveConfig(
            tmp, "[CAM]\ndriver = CCameraSensor\nprocess_rate = 5\ngraber_type = image_dir\n"),
        {});
  });
  EXPECT_NE(typo.find("did you mean grabber_type?"), std::string::npos) << typo;
}

TEST(LiveSource, CommonKeysAreChecked) {
  TempDir tmp;
  std::string e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(TestLiveConfig(tmp, "[CAM]\ndriver = CCameraSensor\ngrabber_type = image_dir\n"),
               {});
  });
  EXPECT_NE(e.find("live.ini [CAM]: missing required key process_rate"), std::string::npos) << e;
  e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(TestLiveConfig(tmp, "[CAM]\ndriver = CCameraSensor\nprocess_rate = 2Hz\n"), {});
  });
  EXPECT_NE(e.find("live.ini [CAM] process_rate = \"2Hz\": expected a number > 0"),
            std::string::npos)
      << e;
  e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(TestLiveConfig(tmp, "[CAM]\ndriver = CCameraSensor\nprocess_rate = 0\n"), {});
  });
  EXPECT_NE(e.find("process_rate = \"0\""), std::string::npos) << e;
}

TEST(LiveSource, IgnoredSectionKeysMustBeReadByADriver) {
  TempDir tmp;
  const std::string e = evermap::testing::ConfigErrorOf([&] {
    LiveSource(TestLiveConfig(tmp,
                              "[CAM]\ndriver = CCameraSensor\nprocess_rate = 5\n"
                              "[NOTES]\nrawlog-grabber-ignore = true\nanything = 1\n"),
               {});
  });
  EXPECT_NE(e.find("live.ini [NOTES] anything: no driver reads this key"), std::string::npos) << e;
}

TEST(LiveSource, AnExistingRecordingIsNeverOverwritten) {
  TempDir tmp;
  const LiveConfig config =
      TestLiveConfig(tmp, "[CAM]\ndriver = CCameraSensor\nprocess_rate = 5\n");
  // The names of this second and the next few (the construction takes ms).
  const std::time_t t0 = std::time(nullptr);
  for (int k = 0; k < 5; ++k) {
    evermap::testing::WriteBytes(RawlogGrabberPaths(config.global.rawlog_prefix, "", t0 + k).rawlog,
                                 {1, 2, 3});
  }
  EXPECT_THROW(LiveSource(config, {}), IoError);
  EXPECT_EQ(
      evermap::testing::ReadBytes(RawlogGrabberPaths(config.global.rawlog_prefix, "", t0).rawlog)
          .size(),
      3u);
}

TEST(LiveSource, ShippedIniConfiguresItsDrivers) {
  // Every key of ini/live*.ini is read by its driver (nothing runs here).
  int files = 0;
  for (const auto& e : fs::directory_iterator(evermap::testing::SourceDir() / "ini")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("live", 0) != 0 || e.path().extension() != ".ini") continue;
    // live_sim.ini drives the simulator's CEvermapSimSensor, which only
    // programs linking evermap_sim register; test_sim_live checks it the same
    // way (SimSensor tests in tests/sim).
    if (name == "live_sim.ini") continue;
    SCOPED_TRACE(name);
    const LiveConfig config = LiveConfig::Load(e.path().string());
    EXPECT_GE(config.SensorCount(), 1u);
    EXPECT_NO_THROW(LiveSource(config, {}));
    ++files;
  }
  EXPECT_GE(files, 1);
}

TEST(RawlogGrabberPaths, NamesAsRawlogGrabber) {
  std::tm t{};
  t.tm_year = 2026 - 1900;
  t.tm_mon = 10;
  t.tm_mday = 2;
  t.tm_hour = 8;
  t.tm_min = 5;
  t.tm_sec = 9;
  t.tm_isdst = -1;
  const std::time_t now = std::mktime(&t);  // local time, as rawlog-grabber
  LiveRecordingPaths p = RawlogGrabberPaths("./data/office", "", now);
  EXPECT_EQ(p.rawlog, "./data/office_2026-11-02_08h05m09s.rawlog");
  EXPECT_EQ(p.images_dir, "./data/office_2026-11-02_08h05m09s_Images");
  p = RawlogGrabberPaths("./data/office", "/rec", now);
  EXPECT_EQ(p.rawlog, "/rec/office_2026-11-02_08h05m09s.rawlog");
}

std::shared_ptr<mrpt::serialization::CSerializable> Obs(Ticks stamp) {
  auto o = std::make_shared<mrpt::obs::CObservationImage>();
  o->timestamp = mrpt::Clock::time_point(mrpt::Clock::duration(stamp));
  return o;
}

TEST(LiveMerger, ReleasesInStampOrderAfterTheWindow) {
  LiveMerger m(100);
  m.Push({30, 0, 0, Obs(30)});
  m.Push({10, 5, 1, Obs(10)});
  m.Push({20, 50, 0, Obs(20)});
  EXPECT_TRUE(m.PopReady(99, false).empty());  // the first arrival has not waited 100 yet
  // At 105: 10 (arrived 5) is due; it is also the smallest stamp.
  auto out = m.PopReady(105, false);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].stamp, 10);
  // 20 (arrived 50) is due at 150 and precedes 30.
  out = m.PopReady(150, false);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].stamp, 20);
  EXPECT_EQ(out[1].stamp, 30);
  EXPECT_EQ(m.late(), 0u);
  EXPECT_EQ(m.buffered(), 0u);
}

TEST(LiveMerger, LateItemsAreDeliveredAndCounted) {
  LiveMerger m(10);
  m.Push({50, 0, 0, Obs(50)});
  ASSERT_EQ(m.PopReady(20, false).size(), 1u);
  m.Push({40, 30, 1, Obs(40)});  // older than what was released
  m.Push({60, 30, 1, Obs(60)});
  const auto out = m.PopReady(0, true);  // flush: everything, in order
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].stamp, 40);
  EXPECT_EQ(out[1].stamp, 60);
  EXPECT_EQ(m.late(), 1u);
}

}  // namespace
}  // namespace evermap::io
