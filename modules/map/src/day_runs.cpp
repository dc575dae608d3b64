#include "evermap/map/day_runs.h"

#include <algorithm>

namespace evermap::map {

std::vector<DayRun> ToDayRuns(std::span<const int64_t> days) {
  std::vector<int64_t> sorted(days.begin(), days.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<DayRun> runs;
  for (int64_t d : sorted) {
    if (!runs.empty() && d <= runs.back().last) continue;  // a repeat
    if (!runs.empty() && d == runs.back().last + 1) {
      runs.back().last = d;
    } else {
      runs.push_back({d, d});
    }
  }
  return runs;
}

std::vector<int64_t> FromDayRuns(std::span<const DayRun> runs) {
  std::vector<int64_t> days;
  for (const DayRun& r : runs) {
    for (int64_t d = r.first;; ++d) {
      days.push_back(d);
      if (d == r.last) break;
    }
  }
  return days;
}

}  // namespace evermap::map
