// The live INI (rawlog-grabber's format, io/live_config.h): [global] read
// strictly, one section per sensor with its keys kept for the driver.
#include <gtest/gtest.h>

#include "error_messages.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/io/live_config.h"

namespace evermap::io {
namespace {

LiveConfig Parse(const std::string& text) {
  return LiveConfig::FromIni(config::IniFile::FromString(text, "live.ini"));
}

std::string ErrorOf(const std::string& text) {
  return evermap::testing::ConfigErrorOf([&] { Parse(text); });
}

TEST(LiveConfig, ReadsGlobalAndSensorSections) {
  const LiveConfig c = Parse(
      "[global]\nrawlog_prefix = ./office\ntime_between_launches = 50\nrawlog_GZ_compress_level = 0\n"
      "reorder_window_ms = 80\n"
      "[CAM]\ndriver = CCameraSensor\nprocess_rate = 2\ngrabber_type = image_dir\n"
      "[CAM_EXTRA]\nrawlog-grabber-ignore = true\nsome_key = 3\n");
  EXPECT_EQ(c.source, "live.ini");
  EXPECT_EQ(c.global.rawlog_prefix, "./office");
  EXPECT_EQ(c.global.time_between_launches_ms, 50);
  EXPECT_EQ(c.global.rawlog_gz_compress_level, 0);
  EXPECT_EQ(c.global.reorder_window_ms, 80);
  EXPECT_EQ(c.global.grabber_period_ms, 1000);  // rawlog-grabber's default
  ASSERT_EQ(c.sections.size(), 2u);
  EXPECT_EQ(c.SensorCount(), 1u);
  EXPECT_EQ(c.sections[0].name, "CAM");
  EXPECT_EQ(c.sections[0].driver, "CCameraSensor");
  EXPECT_FALSE(c.sections[0].ignored);
  ASSERT_EQ(c.sections[0].keys.size(), 2u);  // `driver` is not a driver key
  EXPECT_EQ(c.sections[0].keys[0], (std::pair<std::string, std::string>{"process_rate", "2"}));
  EXPECT_EQ(c.sections[0].keys[1], (std::pair<std::string, std::string>{"grabber_type", "image_dir"}));
  EXPECT_TRUE(c.sections[1].ignored);
  EXPECT_TRUE(c.sections[1].driver.empty());
}

TEST(LiveConfig, DefaultsAreRawlogGrabbers) {
  const LiveConfig c = Parse("[CAM]\ndriver = CCameraSensor\nprocess_rate = 1\n");
  EXPECT_EQ(c.global.rawlog_prefix, "dataset");
  EXPECT_EQ(c.global.time_between_launches_ms, 300);
  EXPECT_EQ(c.global.rawlog_gz_compress_level, 1);
}

TEST(LiveConfig, ErrorsNameFileSectionAndKey) {
  const std::string sensor = "[CAM]\ndriver = CCameraSensor\nprocess_rate = 1\n";
  std::string e = ErrorOf("[global]\nrawlog_prefx = x\n" + sensor);
  EXPECT_NE(e.find("live.ini"), std::string::npos) << e;
  EXPECT_NE(e.find("rawlog_prefx"), std::string::npos) << e;
  e = ErrorOf("[global]\nrawlog_GZ_compress_level = 12\n" + sensor);
  EXPECT_NE(e.find("[global] rawlog_GZ_compress_level"), std::string::npos) << e;
  e = ErrorOf("[global]\ntime_between_launches = 12xyz\n" + sensor);
  EXPECT_NE(e.find("time_between_launches"), std::string::npos) << e;
  e = ErrorOf("[global]\nuse_sensoryframes = true\n" + sensor);
  EXPECT_NE(e.find("use_sensoryframes = true"), std::string::npos) << e;
  e = ErrorOf("[CAM]\nprocess_rate = 1\n");
  EXPECT_NE(e.find("live.ini [CAM]: no `driver = <class>`"), std::string::npos) << e;
  e = ErrorOf("[global]\nrawlog_prefix = x\n");
  EXPECT_NE(e.find("no sensor section"), std::string::npos) << e;
  e = ErrorOf("[CAM]\ndriver = CCameraSensor\nprocess_rate = 1\nprocess_rate = 2\n");
  EXPECT_NE(e.find("process_rate"), std::string::npos) << e;  // duplicate key
}

TEST(LiveConfig, IgnoredSectionsNeedNoDriver) {
  const LiveConfig c = Parse(
      "[CAM]\ndriver = CCameraSensor\nprocess_rate = 1\n[OPTS]\nrawlog-grabber-ignore = yes\n");
  EXPECT_EQ(c.SensorCount(), 1u);
  EXPECT_TRUE(c.sections[1].keys.empty());
}

}  // namespace
}  // namespace evermap::io
