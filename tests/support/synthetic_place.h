// A synthetic place for the temporal tests: a sensor at (0, 0, 1) looking
// along +x at a wall 4 m away; a box 2 m away is present 9:00-17:00 on
// weekdays. Times from Monday 2026-11-02T00:00Z.
#pragma once

#include <cmath>

#include "evermap/core/time.h"
#include "evermap/temporal/frame.h"

namespace evermap::temporal::testing {

inline Ticks Monday() { return ParseIsoUtc("2026-11-02T00:00"); }

inline bool ObjectPresent(Ticks t) {
  const int64_t s = (t - Monday()) / kTicksPerSecond;
  const int64_t day = s / 86400 % 7;  // 0 = Monday
  const double hour = static_cast<double>(s % 86400) / 3600.0;
  return day < 5 && hour >= 9.0 && hour < 17.0;
}

// The returns of a fan of rays (y in [-1, 1], z in [0.5, 1.5]) at time t.
inline Cloud SyntheticScan(Ticks t) {
  Cloud c;
  const bool present = ObjectPresent(t);
  for (int iy = -10; iy <= 10; ++iy) {
    for (int iz = -5; iz <= 5; ++iz) {
      const float y = 0.1f * iy, z = 1.0f + 0.1f * iz;
      const bool hits_box = present && std::abs(y) <= 0.4f && z <= 1.4f;
      c.emplace_back(hits_box ? 2.05f : 4.05f, y, z);
    }
  }
  return c;
}

}  // namespace evermap::temporal::testing
