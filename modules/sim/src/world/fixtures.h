// Doors, the cleaning cart and the lighting at a time t.
//
// Light: the office keeps UTC as local time. Daylight through the windows is
// sin(pi f) with f = (hour - sunrise_h) / (sunset_h - sunrise_h) in (0, 1)
// and 0 otherwise, scaled per day by 1 - cloudiness * U(day); the sun moves
// from east (sunrise) over south (noon) to west. Lamps are 1 while on (see
// day_plan.h), else 0.
#pragma once

#include <vector>

#include "evermap/sim/scene.h"
#include "world/calendar.h"
#include "world/day_plan.h"
#include "world/layout.h"
#include "world/world_config.h"

namespace evermap::sim::world {

// Which cart stop (0-based) the cart is at, given it is present at t.
int CartStop(const WorldConfig& c, const Interval& cart, Ticks t);
Ticks CartStopStart(const WorldConfig& c, const Interval& cart, int stop);

void AddDoors(std::vector<Box>& out, const Layout& layout, const DayPlan& plan, Ticks t);
void AddCart(std::vector<Box>& out, const WorldConfig& c, const Layout& layout, const DayPlan& plan,
             Ticks t);
Lighting LightingAt(const WorldConfig& c, const Calendar& cal, const Layout& layout,
                    const DayPlan& plan, Ticks t);

}  // namespace evermap::sim::world
