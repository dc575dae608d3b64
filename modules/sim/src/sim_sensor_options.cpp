// The sensor section of CEvermapSimSensor (sim_sensor.h), read strictly.
#include <sstream>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/sim/sim_sensor.h"

namespace evermap::sim {
namespace {

using config::Range;

std::optional<double> Period(const config::IniSection& s, const std::string& key) {
  if (!s.Has(key)) return std::nullopt;
  return s.GetDouble(key, Range::Closed(0, 60));
}

std::optional<std::string> Label(const config::IniSection& s, const std::string& key) {
  if (!s.Has(key)) return std::nullopt;
  std::string label = s.GetString(key);
  if (label.empty()) throw ConfigError(s.Where(key) + " is empty: expected a sensor label");
  return label;
}

SimSensorSet ParseSensors(const config::IniSection& s) {
  SimSensorSet set;
  std::stringstream in(s.GetString("sensors"));
  bool any = false;
  for (std::string item; std::getline(in, item, ',');) {
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    bool* flag = item == "panorama" ? &set.panorama
                 : item == "rgbd"   ? &set.rgbd
                 : item == "sonar"  ? &set.sonar
                 : item == "laser"  ? &set.laser
                 : item == "odometry" ? &set.odometry
                                      : nullptr;
    if (flag == nullptr) {
      throw ConfigError(s.Where("sensors") + " = " + config::QuoteValue(s.GetString("sensors")) + ": " +
                        config::QuoteValue(item) + " is not a sensor; expected a comma list of panorama, rgbd, "
                        "sonar, laser, odometry");
    }
    *flag = true;
    any = true;
  }
  if (!any) throw ConfigError(s.Where("sensors") + " is empty: list at least one of panorama, rgbd, sonar, laser, odometry");
  return set;
}

}  // namespace

SimSensorOptions SimSensorOptions::FromConfig(const config::IniSection& s) {
  SimSensorOptions o;
  // MRPT's common keys (CGenericSensor::loadConfig has read them already).
  for (const char* key : {"driver", "process_rate", "max_queue_len", "grab_decimation"}) s.GetString(key, "");
  o.label = s.GetString("sensorLabel", o.label);
  o.simulation = s.GetString("simulation", o.simulation);
  if (o.simulation.empty()) throw ConfigError(s.Where("simulation") + " is empty: expected a simulation name");
  o.spec = SimulationSpec::FromConfig(s);
  const std::string scenario = s.GetChoice("scenario", {"teach", "route", "patrol", "robot"}, "route");
  o.scenario = scenario == "teach"   ? SimSensorScenario::kTeach
               : scenario == "route" ? SimSensorScenario::kRoute
               : scenario == "patrol" ? SimSensorScenario::kPatrol
                                      : SimSensorScenario::kRobot;
  o.days = static_cast<int>(s.GetInt("days", 1, Range::Closed(1, kMaxRecordDays)));
  if (o.scenario == SimSensorScenario::kTeach && o.days != 1) {
    throw ConfigError(s.Where("days") + " = " + std::to_string(o.days) + ": the teach scenario records one run");
  }
  o.seed = static_cast<std::uint64_t>(s.GetInt("seed", 1, Range::Closed(0, 9.0e15)));
  if (s.Has("sensors")) o.sensors = ParseSensors(s);
  o.ground_truth = s.GetBool("ground_truth", true);
  o.panorama_period_s = Period(s, "panorama_period_s");
  o.rgbd_period_s = Period(s, "rgbd_period_s");
  o.sonar_period_s = Period(s, "sonar_period_s");
  o.laser_period_s = Period(s, "laser_period_s");
  if (s.Has("odometry_period_s")) o.odometry_period_s = s.GetDouble("odometry_period_s", Range::Closed(0.01, 10));
  o.panorama_label = Label(s, "panorama_label");
  o.rgbd_label = Label(s, "rgbd_label");
  o.sonar_label = Label(s, "sonar_label");
  o.laser_label = Label(s, "laser_label");
  o.odometry_label = Label(s, "odometry_label");
  return o;
}

SimSensorPlan PlanSimSensor(const SimSensorOptions& o, const RigOptions& rig, const RecordOptions& record) {
  SimSensorPlan plan{rig, record, {}};
  RecordOptions& r = plan.record;
  r.seed = o.seed;
  if (o.panorama_period_s) r.panorama_period_s = *o.panorama_period_s;
  if (o.rgbd_period_s) r.rgbd_period_s = *o.rgbd_period_s;
  if (o.sonar_period_s) r.sonar_period_s = *o.sonar_period_s;
  if (o.laser_period_s) r.laser_period_s = *o.laser_period_s;
  if (o.odometry_period_s) r.odometry_period_s = *o.odometry_period_s;
  if (o.panorama_label) plan.rig.panorama.label = *o.panorama_label;
  if (o.rgbd_label) plan.rig.rgbd.label = *o.rgbd_label;
  if (o.sonar_label) plan.rig.sonar.label = *o.sonar_label;
  if (o.laser_label) plan.rig.laser.label = *o.laser_label;
  if (o.odometry_label) plan.rig.odometry.label = *o.odometry_label;

  const bool patrol = o.scenario == SimSensorScenario::kPatrol;
  SimSensorSet& s = plan.sensors;
  if (o.sensors) {
    s = *o.sensors;
    const auto need = [&](bool selected, double period, const char* name) {
      if (selected && period <= 0) {
        throw ConfigError(std::string("sensors lists ") + name + " but " + name +
                          "_period_s is 0 (set " + name + "_period_s > 0 in the sensor section or [sim_record])");
      }
    };
    if (!patrol) {
      need(s.panorama, r.panorama_period_s, "panorama");
      need(s.rgbd, r.rgbd_period_s, "rgbd");
    }
    need(s.sonar, r.sonar_period_s, "sonar");
    need(s.laser, r.laser_period_s, "laser");
    if (s.laser && !rig.laser.enabled) {
      throw ConfigError("sensors lists laser but the rig's laser is disabled (set enabled = true in [sim_laser] of sim_ini)");
    }
  } else {
    s.panorama = patrol || r.panorama_period_s > 0;
    s.rgbd = patrol || r.rgbd_period_s > 0;
    s.sonar = r.sonar_period_s > 0;
    s.laser = rig.laser.enabled && r.laser_period_s > 0;
    s.odometry = true;
  }
  // What is not selected is not computed (odometry's period also paces the
  // ground truth, so it stays; its observations are dropped instead).
  if (!s.panorama) r.panorama_period_s = 0;
  if (!s.rgbd) r.rgbd_period_s = 0;
  if (!s.sonar) r.sonar_period_s = 0;
  if (!s.laser) r.laser_period_s = 0;
  plan.rig.laser.enabled = s.laser;
  config::ThrowIfInvalid(plan.record, "sensor periods");
  return plan;
}

}  // namespace evermap::sim
