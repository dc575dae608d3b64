// Options of the feature memory: how many short-term (STM) and long-term
// (LTM) stages a feature passes through (Dayoub, Cielniak and Duckett; the
// paper's defaults are n = 3 and r = 7).
#pragma once

#include <optional>
#include <string>

namespace evermap::config {
class IniSection;
}

namespace evermap::memory {

// A stage is persisted in 7 bits of one byte (the eighth is the store).
inline constexpr int kMaxStages = 127;

struct MemoryOptions {
  int stm_stages = 3;  // n: detections in a row that promote a feature to LTM
  int ltm_stages = 7;  // r: updates in a row an LTM feature may be missed

  // Section [memory]; keys stm_stages, ltm_stages, both optional.
  static MemoryOptions FromConfig(const config::IniSection& section);
  // Each count must be in [1, kMaxStages].
  std::optional<std::string> Validate() const;
  friend bool operator==(const MemoryOptions&, const MemoryOptions&) = default;
};

}  // namespace evermap::memory
