// Slow and one-off changes.
//  - Poster k shows "generation" g = floor((d + phase_k) / N) where d is the
//    day index counted from poster_change_h (so a replacement happens at
//    poster_change_h on a day with (d + phase_k) mod N == 0) and phase_k is a
//    hashed per-poster offset in [0, N), so posters are not all replaced on
//    the same day. The look (texture seed, colour) is a hash of (k, g).
//  - plant_1 grows in daily steps at midnight: height on day index d >= 0 is
//    min(max, h0 + rate * d); before the epoch it is h0.
//  - box_delivery is present from day `day` at arrive_h (day 1 = the epoch)
//    until day `day + days` at remove_h.
#pragma once

#include <cstdint>
#include <vector>

#include "evermap/sim/scene.h"
#include "world/calendar.h"
#include "world/day_plan.h"
#include "world/layout.h"
#include "world/world_config.h"

namespace evermap::sim::world {

int PosterPhase(const WorldConfig& c, int k);
std::int64_t PosterGeneration(const WorldConfig& c, const Calendar& cal, int k, Ticks t);
double PlantHeight(const WorldConfig& c, std::int64_t day);
Interval DeliveryInterval(const WorldConfig& c, const Calendar& cal);

// Posters, plant_1 and (when present) the delivered box at t.
void AddDriftingObjects(std::vector<Box>& out, const WorldConfig& c, const Calendar& cal,
                        const Layout& layout, Ticks t);

}  // namespace evermap::sim::world
