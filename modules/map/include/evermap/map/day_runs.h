// Sets of day numbers as sorted runs [first, last]: how map.evmm stores
// HybridMap::applied_days (a map updated daily is one run, whatever its
// age), and the in-memory list they expand to.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace evermap::map {

struct DayRun {
  int64_t first = 0;
  int64_t last = 0;  // >= first
  friend bool operator==(const DayRun&, const DayRun&) = default;
};

// The runs of `days` (any order, repeats allowed): ascending, disjoint and
// never adjacent (a gap of at least one day between runs).
std::vector<DayRun> ToDayRuns(std::span<const int64_t> days);

// Every day of `runs`, ascending. The runs must be as ToDayRuns returns them.
std::vector<int64_t> FromDayRuns(std::span<const DayRun> runs);

}  // namespace evermap::map
