// Day numbering and time of day for the simulated office.
//
// Times are evermap::Ticks (100 ns since 1601-01-01T00:00Z). The office keeps
// UTC as its local time (no time zones, no daylight saving). Day 1 is the
// epoch date of the world file ([world] epoch, a midnight); day n starts at
// epoch + (n - 1) days. Internally code uses the 0-based day index
// (day number - 1); times before the epoch have negative indices and follow
// the same weekly schedules.
#pragma once

#include <cstdint>

#include "evermap/core/time.h"

namespace evermap::sim::world {

inline constexpr Ticks kTicksPerHour = 3600 * kTicksPerSecond;
inline constexpr Ticks kTicksPerDay = 24 * kTicksPerHour;

// Floor division and modulo for negative numerators.
constexpr std::int64_t FloorDiv(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0);
}
constexpr std::int64_t FloorMod(std::int64_t a, std::int64_t b) { return a - FloorDiv(a, b) * b; }

// Ticks of a time of day given in hours, rounded to whole seconds so that
// schedule times print cleanly.
Ticks HoursToTicks(double hours);

class Calendar {
 public:
  explicit Calendar(Ticks epoch) : epoch_(epoch) {}
  Ticks epoch() const { return epoch_; }
  // 0-based day index of t (day number - 1).
  std::int64_t DayIndex(Ticks t) const { return FloorDiv(t - epoch_, kTicksPerDay); }
  Ticks DayStart(std::int64_t day) const { return epoch_ + day * kTicksPerDay; }
  // The instant `hours` after the start of day `day`.
  Ticks At(std::int64_t day, double hours) const { return DayStart(day) + HoursToTicks(hours); }
  // 0 = Monday ... 6 = Sunday (1601-01-01, tick 0, was a Monday).
  int Weekday(std::int64_t day) const {
    return static_cast<int>(FloorMod(FloorDiv(DayStart(day), kTicksPerDay), 7));
  }
  bool IsWorkday(std::int64_t day) const { return Weekday(day) < 5; }

 private:
  Ticks epoch_;
};

}  // namespace evermap::sim::world
