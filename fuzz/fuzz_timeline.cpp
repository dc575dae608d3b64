// libFuzzer target: arbitrary bytes as a spectral timeline, in both forms.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "evermap/core/error.h"
#include "evermap/spectral/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (int form = 0; form < 2; ++form) {
    evermap::spectral::TimelineFormat format;
    if (form == 1) format.sample_period_s = 1.0;
    try {
      const auto tl = evermap::spectral::ParseTimeline(text, "fuzz", format);
      if (tl.times_s.size() != tl.values.size()) __builtin_trap();
    } catch (const evermap::Error&) {
    }
  }
  return 0;
}
