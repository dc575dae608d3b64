// People at their desks and in meetings, the chairs they move, and the
// things they bring (laptop, bag, mug): poses and boxes at a time t, from a
// DayPlan.
//
// Chairs: a desk chair stands pushed in under its desk until its user sits
// down; while the user sits it is pulled out (a per-sitting jitter); when the
// user gets up it is left where it was, pushed back by a random amount and
// turned (per departure); when the cleaners finish (chairs_pushed_in) every
// chair is pushed in again. So the chair's pose changes exactly at its user's
// desk arrivals and departures and at the end of cleaning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evermap/sim/scene.h"
#include "world/day_plan.h"
#include "world/layout.h"

namespace evermap::sim::world {

// World pose of desk chair k (0-based) at t, whose day plan is `plan`.
Pose2 DeskChairPose(const Layout& layout, const DayPlan& plan, std::uint64_t seed, int k, Ticks t);

// The times during `plan`'s day at which desk chair k moves, with what
// happened ("pulled out", "left out", "pushed in").
struct ChairMove {
  Ticks time;
  std::string detail;
};
std::vector<ChairMove> DeskChairMoves(const DayPlan& plan, int k);

// Extra meeting chair k in the week of `day` (small weekly jitter).
Pose2 MeetingChairPose(const Layout& layout, std::uint64_t seed, int k, std::int64_t day);

// Boxes of person k sitting on a chair at `chair`.
void AddPerson(std::vector<Box>& out, const Pose2& chair, std::uint64_t seed, int k,
               std::uint32_t id);

// Everything of persons and desk chairs at t: people, desk chairs, laptops,
// bags, mugs, extra meeting chairs.
void AddPeopleAndChairs(std::vector<Box>& out, const Layout& layout, const DayPlan& plan,
                        std::uint64_t seed, Ticks t);

}  // namespace evermap::sim::world
