// Part (b) of the soak: a year of spectral-octree growth, through the path
// of `evermap temporal build` (app/temporal_command.cpp): one
// TemporalMapBuilder is fed every range frame (place assignment, ICP to the
// place's reference cloud, ray casting into the spectral octree); at every
// month end the model is fitted (TemporalMapBuilder::Finish, as the command
// does once at the end of its rawlog), saved with SaveTemporalMap and read
// back with LoadTemporalMap. Options: ini/temporal.ini (0.25 m cells).
//
// The scene (seeded): one place "lab" at the origin in a 6 x 5 x 2.5 m room,
// observed 4 times a day (07:30, 12:00, 16:30, 21:00, +-20 min) by a
// panoramic range sensor 1 m above the floor (180 x 17 rays, azimuth 2 deg,
// elevation -40..40 deg in 5 deg steps) from within 0.2 m of the place,
// odometry with 5 cm / 2 deg error. In the room: a static desk; a door in
// the +x wall, open on weekdays 08:00-19:00 (then the rays reach a corridor
// wall 2.5 m further); three chairs moved every day; a person present on
// weekdays 09:00-18:00 with p = 0.6; a cabinet moved to a new place on 1 day
// in 45; brand-new clutter (boxes of 0.3-0.6 m) appearing with p = 0.3 per
// day, each staying 1-20 days.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "soak_report.h"

namespace evermap::soak {

struct OctreeSoakOptions {
  int days = 365;
  uint64_t seed = 2027;
  int every = 0;         // rows every N days instead of monthly (soak_calendar.h)
  std::string dir;           // the model is <dir>/soak.evtm
  std::string temporal_ini;  // octree and registration options
};

// Runs the simulation; `emit` receives one row per month (part "octree").
void RunOctreeSoak(const OctreeSoakOptions& options, const std::function<void(const Row&)>& emit);

}  // namespace evermap::soak
