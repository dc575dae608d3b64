#include "serial_link.h"

#include <stdexcept>

namespace my_robot_base {

SerialLink::SerialLink(const std::string& device, int baud_rate) : device_(device) {
  // TODO: open `device` at `baud_rate` (e.g. mrpt::comms::CSerialPort from
  // mrpt-comms, or termios), wake the base up, start the reader thread.
  // Throw std::runtime_error naming the device if that fails: the message
  // reaches the user through evermap_create_robot.
  (void)baud_rate;
  throw std::runtime_error("link = serial on " + device_ +
                           ": not written yet (fill in the TODOs of examples/robot_plugin/serial_link.cpp)");
}

SerialLink::~SerialLink() {
  // TODO: send a zero-speed frame, stop the reader thread, close the device.
}

bool SerialLink::ReadOdometry(Odometry& odometry) {
  // TODO: copy the latest odometry frame the reader thread decoded (pose
  // integrated from the encoders, speeds, the arrival stamp); false if no
  // frame came for a while.
  (void)odometry;
  return false;
}

bool SerialLink::SendVelocity(double v_mps, double w_rad_s) {
  // TODO: encode and write one speed frame (for a differential drive:
  // left/right wheel speeds v -+ w * track_width / 2); false on a write error.
  (void)v_mps;
  (void)w_rad_s;
  return false;
}

bool SerialLink::ReadObstacles(std::vector<ObstaclePoint>& points) {
  // TODO: turn the latest sonar / bumper / laser readings into points in the
  // robot frame (each sonar: mount pose + range along its axis). An empty
  // list is fine for a base without range sensors.
  points.clear();
  return true;
}

}  // namespace my_robot_base
