// What a rawlog contains: the figures `evermap rawlog info` reports, built
// incrementally from the entries ScanRawlog() decodes.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "evermap/core/time.h"
#include "evermap/io/rawlog_scan.h"

namespace evermap::io {

// All observations of one sensor (label + class).
struct SensorStats {
  std::string label;
  std::string class_name;
  uint64_t count = 0;
  uint64_t stamped = 0;  // observations with a valid timestamp
  Ticks first = 0;
  Ticks last = 0;
  std::map<std::pair<uint32_t, uint32_t>, uint64_t> image_sizes;  // (w, h) -> count
  uint64_t external_images = 0;
  uint32_t min_scan_size = 0;  // over observations with a scan size
  uint32_t max_scan_size = 0;

  double span_s() const { return stamped > 1 ? TicksToSeconds(last - first) : 0.0; }
  // Mean rate over the span; 0 when fewer than two stamped observations.
  double rate_hz() const;
};

enum class RawlogFormat { kEmpty, kSensoryFrames, kObservations, kMixed };
const char* ToString(RawlogFormat format);

class RawlogSummary {
 public:
  void Add(const EntryInfo& entry);

  uint64_t entries() const { return entries_; }
  RawlogFormat format() const;
  const std::map<std::string, uint64_t>& entry_classes() const { return entry_classes_; }
  const std::map<std::string, uint64_t>& observation_classes() const { return observation_classes_; }
  const std::map<std::string, uint64_t>& action_classes() const { return action_classes_; }
  // Sensors ordered by label, then class.
  std::vector<SensorStats> sensors() const;
  // Time span of all stamped observations (first, last); (0, 0) when none.
  std::pair<Ticks, Ticks> time_span() const { return {first_, last_}; }

 private:
  uint64_t entries_ = 0;
  uint64_t paired_entries_ = 0;  // sensory frames and action collections
  std::map<std::string, uint64_t> entry_classes_;
  std::map<std::string, uint64_t> observation_classes_;
  std::map<std::string, uint64_t> action_classes_;
  std::map<std::pair<std::string, std::string>, SensorStats> sensors_;
  Ticks first_ = 0;
  Ticks last_ = 0;
};

}  // namespace evermap::io
