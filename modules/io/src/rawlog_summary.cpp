#include "evermap/io/rawlog_summary.h"

#include <algorithm>

namespace evermap::io {
double SensorStats::rate_hz() const {
  const double span = span_s();
  return span > 0 ? static_cast<double>(stamped - 1) / span : 0.0;
}

const char* ToString(RawlogFormat format) {
  switch (format) {
    case RawlogFormat::kEmpty: return "empty";
    case RawlogFormat::kSensoryFrames: return "action/sensory-frame pairs";
    case RawlogFormat::kObservations: return "plain observations";
    case RawlogFormat::kMixed: return "mixed";
  }
  return "unknown";
}

void RawlogSummary::Add(const EntryInfo& entry) {
  ++entries_;
  ++entry_classes_[entry.class_name];
  if (entry.kind != EntryKind::kObservation) ++paired_entries_;
  const bool actions = entry.kind == EntryKind::kActionCollection;
  for (const ItemInfo& item : entry.items) {
    if (actions) {
      ++action_classes_[item.class_name];
      continue;
    }
    if (item.stamp != 0) {
      first_ = first_ == 0 ? item.stamp : std::min(first_, item.stamp);
      last_ = std::max(last_, item.stamp);
    }
    ++observation_classes_[item.class_name];
    SensorStats& s = sensors_[{item.sensor_label, item.class_name}];
    if (s.count == 0) {
      s.label = item.sensor_label;
      s.class_name = item.class_name;
    }
    ++s.count;
    if (item.stamp != 0) {
      s.first = s.stamped == 0 ? item.stamp : std::min(s.first, item.stamp);
      s.last = s.stamped == 0 ? item.stamp : std::max(s.last, item.stamp);
      ++s.stamped;
    }
    if (item.image_width > 0 || item.image_height > 0) {
      ++s.image_sizes[{item.image_width, item.image_height}];
    }
    if (item.image_external) ++s.external_images;
    if (item.scan_size > 0) {
      s.min_scan_size = s.min_scan_size == 0 ? item.scan_size : std::min(s.min_scan_size, item.scan_size);
      s.max_scan_size = std::max(s.max_scan_size, item.scan_size);
    }
  }
}

RawlogFormat RawlogSummary::format() const {
  if (entries_ == 0) return RawlogFormat::kEmpty;
  if (paired_entries_ == entries_) return RawlogFormat::kSensoryFrames;
  return paired_entries_ == 0 ? RawlogFormat::kObservations : RawlogFormat::kMixed;
}

std::vector<SensorStats> RawlogSummary::sensors() const {
  std::vector<SensorStats> out;
  out.reserve(sensors_.size());
  for (const auto& [key, stats] : sensors_) out.push_back(stats);
  return out;
}

}  // namespace evermap::io
