// Cell indices of a place's map: cells are numbered 0..n-1 in key order;
// kNoCell marks an octree leaf (or a lookup) that is no cell.
#pragma once

#include <cstdint>

namespace evermap::temporal {

inline constexpr uint32_t kNoCell = 0xFFFFFFFFu;

}  // namespace evermap::temporal
