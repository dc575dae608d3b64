#include "world/calendar.h"

#include <cmath>

namespace evermap::sim::world {

Ticks HoursToTicks(double hours) {
  return static_cast<Ticks>(std::llround(hours * 3600.0)) * kTicksPerSecond;
}

}  // namespace evermap::sim::world
