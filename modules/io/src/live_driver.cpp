#include "live_driver.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/hwdrivers/registerAllClasses.h>
#include <mrpt/obs/registerAllClasses.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

#include "evermap/core/error.h"
#include "evermap/core/options.h"

namespace evermap::io::internal {
namespace {

// MRPT 2.5.8 keeps its driver registry private
// (CGenericSensor::get_registered_sensor_classes) and offers no way to list
// it. The rule that explicit instantiations ignore access checks
// ([temp.spec.general]/6) gives a pointer to that function; its signature is
// the one of libmrpt-hwdrivers 2.5.8.
using Registry = std::map<std::string, const mrpt::hwdrivers::TSensorClassId*>;
using RegistryFunction = Registry& (*)();
RegistryFunction DriverRegistryFunction();
template <RegistryFunction F>
struct RegistryAccess {
  friend RegistryFunction DriverRegistryFunction() { return F; }
};
template struct RegistryAccess<&mrpt::hwdrivers::CGenericSensor::get_registered_sensor_classes>;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The file's values for MRPT's readers, recording what they ask for.
class RecordingConfig final : public mrpt::config::CConfigFileBase {
 public:
  explicit RecordingConfig(const LiveConfig& config) {
    for (const LiveSection& s : config.sections) {
      auto& keys = values_[Lower(s.name)];
      names_[Lower(s.name)] = s.name;
      for (const auto& [key, value] : s.keys) keys[Lower(key)] = {key, value};
    }
  }

  void getAllSections(std::vector<std::string>& sections) const override {
    sections.clear();
    for (const auto& [lower, name] : names_) sections.push_back(name);
  }
  void getAllKeys(const std::string& section, std::vector<std::string>& keys) const override {
    keys.clear();
    const auto s = values_.find(Lower(section));
    if (s == values_.end()) return;
    for (const auto& [lower, kv] : s->second) keys.push_back(kv.first);
  }
  void clear() override { values_.clear(); }

  // Keys of `section` asked for so far (as the driver spelt them).
  std::vector<std::string> Asked(const std::string& section) const {
    std::vector<std::string> out;
    const auto s = asked_.find(Lower(section));
    if (s != asked_.end()) out.assign(s->second.begin(), s->second.end());
    return out;
  }
  bool WasAsked(const std::string& section, const std::string& key) const {
    const auto s = asked_lower_.find(Lower(section));
    return s != asked_lower_.end() && s->second.count(Lower(key)) > 0;
  }

 protected:
  void writeString(const std::string& section, const std::string& name, const std::string& str) override {
    values_[Lower(section)][Lower(name)] = {name, str};
  }
  std::string readString(const std::string& section, const std::string& name, const std::string& def,
                         bool fail_if_not_found) const override {
    asked_[Lower(section)].insert(name);
    asked_lower_[Lower(section)].insert(Lower(name));
    const auto s = values_.find(Lower(section));
    if (s != values_.end()) {
      const auto k = s->second.find(Lower(name));
      if (k != s->second.end()) return k->second.second;
    }
    if (fail_if_not_found) throw std::runtime_error("missing required key \"" + name + "\"");
    return def;
  }

 private:
  std::map<std::string, std::map<std::string, std::pair<std::string, std::string>>> values_;
  std::map<std::string, std::string> names_;
  mutable std::map<std::string, std::set<std::string>> asked_;
  mutable std::map<std::string, std::set<std::string>> asked_lower_;
};

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string Where(const LiveConfig& c, const LiveSection& s) { return c.source + " [" + s.name + "]"; }

const std::string* Value(const LiveSection& s, const std::string& key) {
  for (const auto& [k, v] : s.keys) {
    if (Lower(k) == Lower(key)) return &v;
  }
  return nullptr;
}

// The keys every driver reads in CGenericSensor::loadConfig, type-checked.
double CheckCommonKeys(const LiveConfig& c, const LiveSection& s) {
  const std::string* rate = Value(s, "process_rate");
  if (rate == nullptr) {
    throw ConfigError(Where(c, s) + ": missing required key process_rate (Hz, > 0: how often the driver's "
                      "doProcess() runs)");
  }
  double hz = 0;
  if (config::ParseDouble(*rate, hz) || !(hz > 0)) {
    throw ConfigError(Where(c, s) + " process_rate = " + config::QuoteValue(*rate) + ": expected a number > 0 (Hz)");
  }
  for (const char* key : {"max_queue_len", "grab_decimation"}) {
    const std::string* v = Value(s, key);
    int64_t n = 0;
    if (v != nullptr && (config::ParseInt(*v, n) || n < 0 || n > 1000000)) {
      throw ConfigError(Where(c, s) + " " + key + " = " + config::QuoteValue(*v) +
                        ": expected an integer in [0, 1000000]");
    }
  }
  return hz;
}

}  // namespace

void RegisterDriverClasses() {
  mrpt::obs::registerAllClasses_mrpt_obs();
  mrpt::hwdrivers::registerAllClasses_mrpt_hwdrivers();
}

std::vector<std::string> RegisteredDriverClasses() {
  RegisterDriverClasses();
  std::vector<std::string> names;
  for (const auto& [name, id] : DriverRegistryFunction()()) names.push_back(name);
  return names;  // std::map: sorted
}

std::vector<ConfiguredDriver> ConfigureDrivers(const LiveConfig& config) {
  RegisterDriverClasses();
  RecordingConfig recording(config);
  std::vector<ConfiguredDriver> drivers;
  for (const LiveSection& s : config.sections) {
    if (s.ignored) continue;
    ConfiguredDriver d;
    d.section = s.name;
    d.driver = s.driver;
    d.process_rate_hz = CheckCommonKeys(config, s);
    d.sensor.reset(mrpt::hwdrivers::CGenericSensor::createSensor(s.driver));
    if (!d.sensor) {
      std::string msg = Where(config, s) + " driver = " + config::QuoteValue(s.driver) +
                        ": no such mrpt::hwdrivers class";
      const std::vector<std::string> known = RegisteredDriverClasses();
      if (auto near = config::SuggestName(s.driver, known)) msg += " (did you mean " + *near + "?)";
      throw ConfigError(msg + "; registered classes: " + Join(known));
    }
    try {
      d.sensor->loadConfig(recording, s.name);
    } catch (const std::exception& e) {
      throw ConfigError(Where(config, s) + ": driver " + s.driver + " rejected its configuration: " +
                        DriverMessage(e.what()));
    }
    d.label = d.sensor->getSensorLabel();
    for (const auto& [key, value] : s.keys) {
      if (recording.WasAsked(s.name, key)) continue;
      std::string msg = Where(config, s) + " " + key + ": not a key of driver " + s.driver +
                        " (it reads none with this name in this configuration)";
      if (auto near = config::SuggestName(key, recording.Asked(s.name))) msg += "; did you mean " + *near + "?";
      throw ConfigError(msg);
    }
    drivers.push_back(std::move(d));
  }
  for (const LiveSection& s : config.sections) {
    if (!s.ignored) continue;
    for (const auto& [key, value] : s.keys) {
      if (!recording.WasAsked(s.name, key)) {
        throw ConfigError(Where(config, s) + " " + key +
                          ": no driver reads this key (the section is rawlog-grabber-ignore)");
      }
    }
  }
  return drivers;
}

std::string DriverMessage(const std::string& what) {
  // MRPT 2.5.8 (mrpt::exception_to_str):
  //   "==== MRPT exception ====\nMessage:  <text>\nLocation: ...\nCall stack backtrace:..."
  std::string line;
  if (const size_t at = what.find("Message:"); at != std::string::npos) {
    line = what.substr(at + 8);
  } else {
    line = what;
  }
  line = line.substr(0, line.find('\n'));
  const size_t begin = line.find_first_not_of(" \t");
  line = begin == std::string::npos ? "" : line.substr(begin);
  while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
  return line.empty() ? what : line;
}

}  // namespace evermap::io::internal
