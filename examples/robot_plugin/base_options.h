// The plugin's INI section (my_base.ini is an example):
//   [robot]
//   link                = serial         (serial: your base | loopback: no hardware, loopback_link.h)
//   device              = /dev/ttyUSB0   (serial only)
//   baud_rate           = 115200         (serial only)
//   max_speed_mps       = 0.5            (commands are clamped to these limits)
//   max_turn_rate_rad_s = 1.0
//   command_timeout_s   = 0.5            (no command for this long: the base stops by itself)
// Read strictly: an unknown key, a missing `link`, or a malformed number is
// an error naming the file, the section and the key. The key
// rawlog-grabber-ignore is accepted, so the section can live in the
// rawlog-grabber INI given to `evermap navigate --live`. MRPT's INI reader
// keeps anything after the value, so comments go on lines of their own.
#pragma once

#include <string>

namespace my_robot_base {

struct BaseOptions {
  std::string link;  // "serial" | "loopback"
  std::string device = "/dev/ttyUSB0";
  int baud_rate = 115200;
  double max_speed_mps = 0.5;
  double max_turn_rate_rad_s = 1.0;
  double command_timeout_s = 0.5;

  // std::runtime_error with the message described above.
  static BaseOptions Load(const std::string& ini_file, const std::string& section);
};

}  // namespace my_robot_base
