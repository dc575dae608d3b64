// What happens on one day, computed from (config, seed, day index) alone.
// SceneAt, IsPresent and Events all read this one plan, which is what keeps
// them consistent. Every interval is half-open [begin, end) and lies within
// its day.
//
// Rules (times from the world file, office.ini as shipped):
//  - Working days are Monday..Friday; nobody comes at weekends.
//  - Person k, on a working day, is absent with absence_probability;
//    otherwise arrives at work_start_h, goes to lunch at lunch_start_h, comes
//    back at lunch_end_h and leaves at work_end_h, each jittered per person
//    and day (uniform +- arrival_jitter_min / lunch_jitter_min).
//  - On the meeting weekday persons 1..attendees sit in the meeting area
//    during [start_h, end_h) (arriving 10 min before it at the latest); the
//    extra meeting chairs stand there from 15 min before to 15 min after.
//  - A laptop and a bag (each with its probability per person and day) come
//    and go with their owner (first arrival .. last departure); a mug (with
//    its probability) appears 10..90 min after arrival and is collected when
//    the cleaners come.
//  - The cleaning cart is there on working days in [start_h, end_h), visiting
//    its stops in equal shares of that time; at end_h every chair has been
//    pushed back in.
//  - Doors are open on working days in [open_h, close_h).
//  - Lamps are on on working days in [lamps_on_h, lamps_off_h) and while the
//    cleaners work.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "evermap/core/time.h"
#include "world/calendar.h"
#include "world/world_config.h"

namespace evermap::sim::world {

struct Interval {
  Ticks begin = 0;
  Ticks end = 0;
  bool Contains(Ticks t) const { return begin <= t && t < end; }
};

// A stretch of time a person spends in one seat.
struct Segment {
  Interval when;
  int seat = -1;  // -1: at their own desk; k >= 0: meeting seat k
};

struct PersonDay {
  std::vector<Segment> segments;  // sorted; consecutive ones may touch
  std::optional<Interval> laptop, bag, mug;
  bool Present(Ticks t) const;
  // -2 if absent at t, else the seat (see Segment).
  int SeatAt(Ticks t) const;
};

struct DayPlan {
  std::int64_t day = 0;
  bool workday = false;
  std::vector<PersonDay> people;
  std::optional<Interval> meeting_chairs;
  std::optional<Interval> cart;
  Ticks chairs_pushed_in = 0;  // cleaning end (working days)
  std::optional<Interval> entrance_open, storeroom_open;
  std::vector<Interval> lamps_on;  // sorted, disjoint, not touching
};

DayPlan PlanDay(const WorldConfig& config, const Calendar& calendar, std::int64_t day);

}  // namespace evermap::sim::world
