// CEvermapSimSensor, the MRPT driver class of sim_sensor.h (contract
// there). Private to the sim module: users create it through MRPT's factory
// (CGenericSensor::createSensor("CEvermapSimSensor")) after
// RegisterSimSensorDriver().
#pragma once

#include <memory>
#include <random>
#include <vector>

#include <mrpt/hwdrivers/CGenericSensor.h>

#include "evermap/sim/drive_log.h"
#include "evermap/sim/sim_sensor.h"
#include "sim_sensor_stream.h"

namespace evermap::sim {

class CEvermapSimSensor : public mrpt::hwdrivers::CGenericSensor {
  DEFINE_GENERIC_SENSOR(CEvermapSimSensor)

 public:
  CEvermapSimSensor();
  ~CEvermapSimSensor() override;

  void initialize() override;
  void doProcess() override;

  const SimSensorOptions& options() const { return options_; }

 protected:
  void loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& config, const std::string& section) override;

 private:
  // Sensing at the attached robot: built when a robot (generation) appears.
  struct RobotSensing;

  bool Keep(const mrpt::obs::CObservation& observation) const;
  void SenseAtRobot();

  SimSensorOptions options_;
  std::string section_;
  std::shared_ptr<SharedSimulation> simulation_;
  SimSensorPlan plan_;
  std::unique_ptr<detail::PacedRecording> recording_;
  std::unique_ptr<RobotSensing> robot_;
  std::uint64_t delivered_ = 0;
};

}  // namespace evermap::sim
