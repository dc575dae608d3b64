// What the world exports share about a simulated box. Internal.
#pragma once

#include <algorithm>
#include <cstdint>

#include "evermap/sim/scene.h"

namespace evermap::exporting {

// Boxes whose bottom is above this height are ceiling: left out of views from above.
inline bool IsCeiling(const sim::Box& box) { return box.centre.z() - box.half_size.z() > 2.5; }

// A linear [0, 1] colour channel as a byte.
inline uint8_t ToByte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace evermap::exporting
