// The configuration of live operation: a rawlog-grabber INI file (MRPT
// 2.5.8's apps/rawlog-grabber), so a user's existing grabber file works.
//
//   [global]
//   rawlog_prefix            = ./dataset   ; the rawlog is <prefix>_YYYY-MM-DD_HHhMMmSSs.rawlog
//   time_between_launches    = 300         ; ms between the start of two sensors
//   rawlog_GZ_compress_level = 1           ; 0 = plain file, 1..9 gzip level
//   GRABBER_PERIOD_MS        = 1000        ; how often the recording is flushed to disk
//   use_sensoryframes        = false       ; only false: evermap records plain observations
//   SF_max_time_span         = 0.25        ; accepted (only used with sensory frames)
//   reorder_window_ms        = 200         ; evermap only (rawlog-grabber ignores it)
//
//   [CAMERA1]                              ; one section per sensor
//   driver       = CCameraSensor           ; a registered mrpt::hwdrivers class
//   process_rate = 2                       ; Hz, > 0 (required, as in rawlog-grabber)
//   ...                                    ; the driver's own keys
//
// Sections named "global" or "" are not sensors, nor are sections with
// `rawlog-grabber-ignore = true` (sub-configuration a driver reads from
// another section). Every key of [global] is one of the above (strict
// reading, core/ini.h: a typo is a ConfigError naming file, section, key).
// The driver keys are kept as text here: which keys a driver reads is only
// known once MRPT's driver has loaded them (live_sensor.h checks that every
// key was read). No MRPT type appears here.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace evermap::config {
class IniFile;
}

namespace evermap::io {

struct LiveGlobalOptions {
  std::string rawlog_prefix = "dataset";
  int64_t time_between_launches_ms = 300;
  int rawlog_gz_compress_level = 1;
  int64_t grabber_period_ms = 1000;
  double sf_max_time_span_s = 0.25;
  int64_t reorder_window_ms = 200;
};

// One [section] of the file with every key as written (after the INI
// preprocessor and comment removal), in file order.
struct LiveSection {
  std::string name;
  std::vector<std::pair<std::string, std::string>> keys;
  bool ignored = false;  // rawlog-grabber-ignore = true
  std::string driver;    // empty for ignored sections
};

struct LiveConfig {
  std::string source;  // the file path (or source name), for messages
  LiveGlobalOptions global;
  std::vector<LiveSection> sections;  // sensors and ignored sections, in file order

  // Parses the file (core/ini.h). ConfigError for an unreadable or malformed
  // file, a bad or unknown [global] key, use_sensoryframes = true, a sensor
  // section without `driver`, or a file without any sensor.
  static LiveConfig Load(const std::string& path);
  static LiveConfig FromIni(const config::IniFile& ini);

  size_t SensorCount() const;
};

}  // namespace evermap::io
