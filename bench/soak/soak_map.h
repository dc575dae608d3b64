// Part (a) of the soak: a year of daily `map update`s of a 10-node map,
// through the library path the command uses (app/map_command.cpp): per day
// LockBundle, LoadBundle, ApplyDailyUpdate (localisation, view choice,
// transfer, matching, the STM/LTM memory update) and SaveBundle.
//
// The views are synthetic but geometrically exact: every node sees its own
// seeded office of 3D points (1.5-6 m away, elevation -25..40 deg), each
// with a random 32-byte ORB-like descriptor, projected into a 1024 x 320
// panorama (elevation -30..45 deg, ini/map.ini) from the view's pose, with
// 0.3 px keypoint noise and 0-8 flipped descriptor bits per sighting.
// Office model per node (seeded, deterministic):
//   core       180 permanent features, each seen with p = 0.92 per view;
//   movable    80 features that come and go (on/off Markov chain, p = 0.15
//              per day each way), seen with p = 0.9 when on;
//   rearranged on 1 day in 30 (per node), 40 % of the movable features are
//              replaced by new ones for good;
//   transient  every day 5-20 % (uniform) of the visible count are brand-new
//              features: 60 % live one day, 30 % 2-7 days, 10 % 10-60 days.
// Two views per node per day: near the node centre (5 cm noise) and 0.4 m
// away, each with a yaw in +-0.5 rad. Options: ini/map.ini.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "soak_report.h"

namespace evermap::soak {

struct MapSoakOptions {
  int days = 365;
  int nodes = 10;
  uint64_t seed = 2027;
  int every = 0;         // rows every N days instead of monthly (soak_calendar.h)
  std::string dir;       // the bundle is <dir>/soak.evmap
  std::string map_ini;   // pipeline options
};

// Runs the simulation; `emit` receives one row per month (part "map").
// Throws what the library throws.
void RunMapSoak(const MapSoakOptions& options, const std::function<void(const Row&)>& emit);

}  // namespace evermap::soak
