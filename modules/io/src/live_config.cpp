#include "evermap/io/live_config.h"

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::io {
namespace {

using config::Range;

LiveGlobalOptions ReadGlobal(const config::IniSection& s) {
  LiveGlobalOptions o;
  o.rawlog_prefix = s.GetString("rawlog_prefix", o.rawlog_prefix);
  if (o.rawlog_prefix.empty()) {
    throw ConfigError(s.Where("rawlog_prefix") + " is empty: expected a path prefix such as ./dataset");
  }
  o.time_between_launches_ms =
      s.GetInt("time_between_launches", o.time_between_launches_ms, Range::Closed(0, 600000));
  o.rawlog_gz_compress_level =
      static_cast<int>(s.GetInt("rawlog_GZ_compress_level", o.rawlog_gz_compress_level, Range::Closed(0, 9)));
  o.grabber_period_ms = s.GetInt("GRABBER_PERIOD_MS", o.grabber_period_ms, Range::Closed(1, 600000));
  o.sf_max_time_span_s = s.GetDouble("SF_max_time_span", o.sf_max_time_span_s, Range::NonNegative());
  if (s.GetBool("use_sensoryframes", false)) {
    throw ConfigError(s.Where("use_sensoryframes") +
                      " = true: evermap records plain observations (rawlog-grabber's default); "
                      "set it to false or remove it");
  }
  o.reorder_window_ms = s.GetInt("reorder_window_ms", o.reorder_window_ms, Range::Closed(0, 10000));
  return o;
}

}  // namespace

LiveConfig LiveConfig::Load(const std::string& path) { return FromIni(config::IniFile::Load(path)); }

LiveConfig LiveConfig::FromIni(const config::IniFile& ini) {
  LiveConfig c;
  c.source = ini.source();
  for (const std::string& name : ini.SectionNames()) {
    const config::IniSection s = ini.Section(name);
    if (name == "global") {
      c.global = ReadGlobal(s);
      continue;
    }
    if (name.empty()) {
      throw ConfigError(ini.source() + ": keys before the first [section]; put them in [global] or a sensor section");
    }
    LiveSection section;
    section.name = name;
    section.ignored = s.GetBool("rawlog-grabber-ignore", false);
    for (const std::string& key : s.Keys()) {
      if (key == "rawlog-grabber-ignore") continue;
      if (key == "driver" && !section.ignored) {
        section.driver = s.GetString(key);
        continue;
      }
      section.keys.emplace_back(key, s.GetString(key));
    }
    if (!section.ignored && section.driver.empty()) {
      throw ConfigError(s.Where() + ": no `driver = <class>` (every section but [global] is a sensor; "
                        "mark a section that a driver reads as rawlog-grabber-ignore = true)");
    }
    c.sections.push_back(std::move(section));
  }
  ini.ExpectAllConsumed();
  if (c.SensorCount() == 0) {
    throw ConfigError(ini.source() + ": no sensor section (one [section] per sensor with `driver = <class>`)");
  }
  return c;
}

size_t LiveConfig::SensorCount() const {
  size_t n = 0;
  for (const LiveSection& s : sections) n += s.ignored ? 0 : 1;
  return n;
}

}  // namespace evermap::io
