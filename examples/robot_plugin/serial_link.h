// YOUR BASE: the link over its serial port (or CAN, or TCP: whatever your
// base speaks). Every TODO in serial_link.cpp is a place where the plugin
// talks to the hardware. Until they are written, creating the robot with
// link = serial fails with a message saying so.
//
// A typical implementation: the constructor opens the device and starts a
// reader thread that parses the base's status frames (encoder odometry,
// sonar/bumper readings) into the latest Odometry / obstacles under a mutex,
// stamping each with mrpt::Clock::now() on arrival; ReadOdometry and
// ReadObstacles copy the latest values (never wait for a frame: evermap calls
// them at its control rate, 10 Hz by default); SendVelocity writes one
// speed frame. The destructor stops the base, stops the thread, closes the
// device.
#pragma once

#include <string>

#include "base_link.h"

namespace my_robot_base {

class SerialLink final : public BaseLink {
 public:
  // std::runtime_error naming the device when it cannot be opened.
  SerialLink(const std::string& device, int baud_rate);
  ~SerialLink() override;
  bool ReadOdometry(Odometry& odometry) override;
  bool SendVelocity(double v_mps, double w_rad_s) override;
  bool ReadObstacles(std::vector<ObstaclePoint>& points) override;

 private:
  std::string device_;
};

}  // namespace my_robot_base
