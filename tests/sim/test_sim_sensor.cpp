// CEvermapSimSensor (sim/sim_sensor.h) configured from INI text as
// rawlog-grabber and `evermap live` configure it: the stream is the
// recorder's stream (same labels, stamps and poses), paced in accelerated
// time; its keys are read strictly; MRPT's factory and evermap's live
// source both accept it.
#include <gtest/gtest.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRobotPose.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/time.h"
#include "evermap/io/live_config.h"
#include "evermap/io/live_source.h"
#include "evermap/sim/recorder.h"
#include "evermap/sim/sim_sensor.h"
#include "evermap/sim/world.h"
#include "in_source_dir.h"
#include "test_files.h"

namespace evermap::sim {
namespace {

namespace fs = std::filesystem;
using evermap::testing::SourceDir;

struct Stamped {
  std::string label;
  Ticks t = 0;
};

using testing::InSourceDir;

std::string Section(const std::string& simulation, const std::string& extra = "") {
  return "[SIM]\ndriver = CEvermapSimSensor\nprocess_rate = 100\nsimulation = " + simulation +
         "\nworld = office\nstart = 2026-11-03T10:00\ntime_factor = 40\nscenario = route\nseed = 3\n"
         "sensors = panorama,rgbd,sonar,odometry\npanorama_period_s = 1.5\nrgbd_period_s = 3\n"
         "sonar_period_s = 0.5\nodometry_period_s = 0.25\n" + extra;
}

std::unique_ptr<mrpt::hwdrivers::CGenericSensor> Configured(const std::string& ini) {
  std::unique_ptr<mrpt::hwdrivers::CGenericSensor> sensor(
      mrpt::hwdrivers::CGenericSensor::createSensor(kSimSensorDriver));
  if (!sensor) throw std::runtime_error("CEvermapSimSensor is not registered");
  mrpt::config::CConfigFileMemory config(ini);
  sensor->loadConfig(config, "SIM");
  return sensor;
}

// What loadConfig threw, as text ("" if nothing).
std::string LoadError(const std::string& ini) {
  try {
    Configured(ini);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Polls the driver as rawlog-grabber does until it ends; returns what it
// delivered and the message it ended with.
std::vector<mrpt::obs::CObservation::Ptr> RunToEnd(mrpt::hwdrivers::CGenericSensor& sensor, std::string& end) {
  std::vector<mrpt::obs::CObservation::Ptr> out;
  sensor.initialize();
  for (;;) {
    try {
      sensor.doProcess();
    } catch (const std::exception& e) {
      end = e.what();
      break;
    }
    for (const auto& [t, object] : sensor.getObservations()) {
      out.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservation>(object));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (const auto& [t, object] : sensor.getObservations()) {
    out.push_back(std::dynamic_pointer_cast<mrpt::obs::CObservation>(object));
  }
  return out;
}

class Collect final : public ObservationSink {
 public:
  void Add(const mrpt::obs::CObservation& o) override { stream.push_back({o.sensorLabel, o.timestamp.time_since_epoch().count()}); }
  std::vector<Stamped> stream;
};

using SimSensor = InSourceDir;

TEST_F(SimSensor, StreamsTheRecordersRouteAtTheConfiguredRatesInAcceleratedTime) {
  auto sensor = Configured(Section("sensor_rates"));
  std::string end;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto delivered = RunToEnd(*sensor, end);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  ASSERT_FALSE(delivered.empty());
  EXPECT_EQ(end, "the simulated route scenario ended after " + std::to_string(delivered.size()) + " observations");

  // The recorder's own stream for the same request.
  RecordOptions record;
  record.seed = 3;
  record.panorama_period_s = 1.5;
  record.rgbd_period_s = 3;
  record.sonar_period_s = 0.5;
  record.odometry_period_s = 0.25;
  const World world = World::Load("ini/worlds/office.ini");
  Collect expected;
  Record(world, RigOptions{}, record, {Scenario::kRoute, ParseIsoUtc("2026-11-03T10:00"), 1}, expected);
  ASSERT_EQ(delivered.size(), expected.stream.size());
  std::map<std::string, std::vector<Ticks>> by_label;
  for (size_t i = 0; i < delivered.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(delivered[i]);
    EXPECT_EQ(delivered[i]->sensorLabel, expected.stream[i].label);
    const Ticks t = delivered[i]->timestamp.time_since_epoch().count();
    EXPECT_EQ(t, expected.stream[i].t);
    if (i > 0) {
      EXPECT_GE(t, delivered[i - 1]->timestamp.time_since_epoch().count());
    }
    by_label[delivered[i]->sensorLabel].push_back(t);
  }
  // Each sensor at its period, stamps strictly increasing.
  const std::map<std::string, double> periods = {
      {"PANO", 1.5}, {"RGBD", 3.0}, {"SONAR", 0.5}, {"ODOMETRY", 0.25}, {"GROUND_TRUTH", 0.25}};
  ASSERT_EQ(by_label.size(), periods.size());
  for (const auto& [label, period] : periods) {
    SCOPED_TRACE(label);
    const std::vector<Ticks>& t = by_label[label];
    ASSERT_GE(t.size(), 10u);
    for (size_t i = 1; i + 1 < t.size(); ++i) {  // the last is the resting pose
      EXPECT_NEAR(TicksToSeconds(t[i] - t[i - 1]), period, 0.021);  // one 20 ms simulation step
    }
  }
  // Accelerated: the 68 s loop took well under its simulated length.
  const double simulated_s = TicksToSeconds(expected.stream.back().t - expected.stream.front().t);
  RecordProperty("wall_s", std::to_string(wall_s));
  RecordProperty("simulated_s", std::to_string(simulated_s));
  EXPECT_GT(simulated_s, 40.0);
}

TEST_F(SimSensor, SensorSelectionLabelsAndGroundTruthSwitch) {
  auto sensor = Configured(
      "[SIM]\ndriver = CEvermapSimSensor\nprocess_rate = 100\nsimulation = sensor_select\nstart = "
      "2026-11-03T10:00\ntime_factor = 100\nscenario = teach\nsensors = panorama, odometry\nground_truth = false\n"
      "panorama_label = CAM360\nodometry_label = WHEELS\n");
  std::string end;
  const auto delivered = RunToEnd(*sensor, end);
  std::map<std::string, int> counts;
  for (const auto& o : delivered) ++counts[o->sensorLabel];
  EXPECT_EQ(counts.size(), 2u);
  EXPECT_GT(counts["CAM360"], 50);
  EXPECT_GT(counts["WHEELS"], 500);
  for (const auto& o : delivered) {
    if (o->sensorLabel == "CAM360") {
      EXPECT_NE(dynamic_cast<const mrpt::obs::CObservationImage*>(o.get()), nullptr);
    }
  }
  EXPECT_EQ(sensor->getSensorLabel(), "SIM");
}

TEST_F(SimSensor, UnknownKeysAndBadValuesAreErrorsNamingTheKey) {
  std::string e = LoadError(Section("errors", "speed_factor = 3\n"));
  EXPECT_NE(e.find("[SIM] speed_factor = \"3\": unknown key"), std::string::npos) << e;
  e = LoadError(Section("errors", "sensor = panorama\n"));
  EXPECT_NE(e.find("sensor = \"panorama\": unknown key (did you mean \"sensors\"?)"), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("time_factor = 40"), 16, "time_factor = 12xyz"));
  EXPECT_NE(e.find("[SIM] time_factor = \"12xyz\""), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("time_factor = 40"), 16, "time_factor = 0"));
  EXPECT_NE(e.find("[SIM] time_factor = \"0\""), std::string::npos) << e;
  e = LoadError(Section("errors", "days = 2\n").replace(Section("errors").find("scenario = route"), 16, "scenario = teach"));
  EXPECT_NE(e.find("the teach scenario records one run"), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("scenario = route"), 16, "scenario = drive"));
  EXPECT_NE(e.find("[SIM] scenario = \"drive\""), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("sensors = panorama"), 18, "sensors = sonar,camera"));
  EXPECT_NE(e.find("\"camera\" is not a sensor"), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("world = office"), 14, "world = no_such_world"));
  EXPECT_NE(e.find("world = \"no_such_world\": no such file, and no ini/worlds/no_such_world.ini"), std::string::npos) << e;
  e = LoadError(Section("errors").replace(Section("errors").find("start = 2026-11-03T10:00"), 24, "start = yesterday"));
  EXPECT_NE(e.find("[SIM] start = \"yesterday\""), std::string::npos) << e;
  EXPECT_EQ(LoadError(Section("errors")), "");

  // A selected sensor without a period is refused when the driver starts.
  auto sensor = Configured(Section("no_rgbd").replace(Section("no_rgbd").find("rgbd_period_s = 3"), 17, "rgbd_period_s = 0"));
  try {
    sensor->initialize();
    ADD_FAILURE() << "rgbd without a period was accepted";
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("sensors lists rgbd but rgbd_period_s is 0"), std::string::npos)
        << error.what();
  }
}

TEST_F(SimSensor, EvermapLiveSourceAcceptsItsKeysAndKeepsGroundTruthAside) {
  evermap::testing::TempDir dir;
  const fs::path ini = dir / "live.ini";
  std::ofstream(ini) << "[global]\nrawlog_prefix = " << (dir / "sim").string() << "\ntime_between_launches = 0\n\n"
                     << Section("live_source").replace(Section("live_source").find("time_factor = 40"), 16,
                                                       "time_factor = 60");
  io::LiveSource source(io::LiveConfig::Load(ini.string()), {});
  std::map<std::string, int> items, truth;
  source.Run([&](const io::SourceItem& item) { ++items[item.observation->sensorLabel]; },
             [&](const io::GroundTruthItem& item) { ++truth[item.observation->sensorLabel]; });
  EXPECT_EQ(items.count("GROUND_TRUTH"), 0u);
  EXPECT_GT(truth["GROUND_TRUTH"], 200);
  EXPECT_GT(items["PANO"], 30);
  EXPECT_GT(items["RGBD"], 15);
  EXPECT_GT(items["SONAR"], 100);
  EXPECT_GT(items["ODOMETRY"], 200);
  const auto sensors = source.Sensors();
  ASSERT_EQ(sensors.size(), 1u);
  EXPECT_EQ(sensors[0].label, "SIM");
  EXPECT_NE(sensors[0].end_reason.find("the simulated route scenario ended after"), std::string::npos)
      << sensors[0].end_reason;
  EXPECT_TRUE(fs::exists(source.recording().rawlog));

  // A key the driver does not know stops the live source before anything runs.
  std::ofstream(ini) << "[global]\nrawlog_prefix = " << (dir / "bad").string() << "\n\n"
                     << Section("live_source", "panorama_rate = 2\n");
  try {
    io::LiveSource bad(io::LiveConfig::Load(ini.string()), {});
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("panorama_rate"), std::string::npos) << e.what();
  }
}

TEST_F(SimSensor, ShippedLiveIniPassesEvermapsDriverChecks) {
  // ini/live_sim.ini (run end to end by LiveSimCli.ShippedSimIniRuns):
  // every key is one the driver reads; nothing runs here.
  evermap::testing::TempDir dir;
  io::LiveSourceOptions options;
  options.record_dir = dir.path().string();
  io::LiveSource source(io::LiveConfig::Load("ini/live_sim.ini"), options);
  const auto sensors = source.Sensors();
  ASSERT_EQ(sensors.size(), 1u);
  EXPECT_EQ(sensors[0].driver, kSimSensorDriver);
  EXPECT_EQ(sensors[0].label, "SIM");
  EXPECT_EQ(sensors[0].process_rate_hz, 50.0);
}

}  // namespace
}  // namespace evermap::sim
