// MRPT's hardware drivers (mrpt::hwdrivers::CGenericSensor) created and
// configured from a live INI (live_config.h), with the checks rawlog-grabber
// lacks: an unknown class names the section and the registered classes, and
// every key of a sensor section must have been read by its driver.
//
// How keys are checked: the driver's loadConfig() reads through a
// CConfigFileBase that records every (section, key) it is asked for (MRPT
// compares names case-insensitively; so does this). A key of a sensor
// section that the driver never asked for, or a key of an ignored section no
// driver asked for, is a ConfigError naming file, section and key, with a
// "did you mean" hint from the keys the driver did ask for. Only the common
// keys of every driver are type-checked here (process_rate > 0 Hz,
// max_queue_len and grab_decimation >= 0); the driver parses its own keys
// (MRPT's reader takes "12xyz" as 12 - a limitation of MRPT, stated here).
//
// Private to the io module (MRPT types only as forward declarations).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "evermap/io/live_config.h"

namespace mrpt::hwdrivers {
class CGenericSensor;
}

namespace evermap::io::internal {

// Registers MRPT's driver and observation classes (Debian links with
// --as-needed, so nothing else guarantees their static registration runs).
void RegisterDriverClasses();

// The class names createSensor() accepts, sorted.
std::vector<std::string> RegisteredDriverClasses();

struct ConfiguredDriver {
  std::string section;
  std::string driver;
  std::string label;        // the sensor label the driver will stamp
  double process_rate_hz = 0;
  std::shared_ptr<mrpt::hwdrivers::CGenericSensor> sensor;  // loaded, not initialised
};

// One driver per sensor section, in file order, each created and loaded
// (not initialised). ConfigError as described above; a driver whose
// loadConfig throws is a ConfigError naming the section and the driver's
// message.
std::vector<ConfiguredDriver> ConfigureDrivers(const LiveConfig& config);

// The first meaningful line of an MRPT exception text (MRPT prefixes the
// message with "file:line: [function]" and appends a call stack).
std::string DriverMessage(const std::string& what);

}  // namespace evermap::io::internal
