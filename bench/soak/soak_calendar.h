// The soak's simulated calendar: day 0 is the teach day, 2027-01-01 (a
// Friday), and days 1..N the updates. Rows are taken at the end of every
// calendar month of 2027 (days 31, 59, ..., 365) and after the last day,
// or, for short runs, every `every` days (and after the last day).
#pragma once

#include <array>

namespace evermap::soak {

inline constexpr std::array<int, 12> kMonthEndDay = {31,  59,  90,  120, 151, 181,
                                                     212, 243, 273, 304, 334, 365};

// The 1-based month (or, with every > 0, period of `every` days) a row
// after `day` belongs to, or 0 if no row is taken after `day`.
inline int MonthOfRow(int day, int last_day, int every = 0) {
  if (every > 0) return day % every == 0 || day == last_day ? (day + every - 1) / every : 0;
  for (size_t m = 0; m < kMonthEndDay.size(); ++m) {
    if (day == kMonthEndDay[m]) return static_cast<int>(m) + 1;
  }
  if (day != last_day) return 0;
  int month = 1;
  for (int end : kMonthEndDay) month += day > end ? 1 : 0;
  return month;
}

}  // namespace evermap::soak
