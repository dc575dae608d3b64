// When the episodic experiment's robots drive (Dayoub et al. §6: 38 runs
// over 8 weeks). Day 1 is a Monday: the teach run at teach_hour, then the
// runs on weekdays only (the office is empty at weekends), spread evenly
// over the weekdays of the period - with 38 runs in 8 weeks (40 weekdays)
// weekdays 0, 1, 2, ... are taken at i * 40 / 38, so 2 are skipped - each at
// a time of day drawn uniformly from [first_hour, last_hour) to the minute,
// from the seed, so runs meet the office in the morning, at lunch and late.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"

namespace evermap::eval {

struct EpisodicSchedule {
  Ticks start = 0;         // day 1, 00:00 UTC; must be a Monday
  int weeks = 8;
  int runs = 38;           // at most one per weekday: 1 .. 5 * weeks
  double teach_hour = 8.0;  // day 1, before the first run
  double first_hour = 9.0;  // run start times of day (UTC hours)
  double last_hour = 17.0;
  uint64_t seed = 1;
  std::optional<std::string> Validate() const;
};

// The teach run's start time.
Ticks TeachTime(const EpisodicSchedule& schedule);
// The runs' start times, ascending, one per chosen weekday. UsageError for an
// invalid schedule (the message names the field).
std::vector<Ticks> RunTimes(const EpisodicSchedule& schedule);

}  // namespace evermap::eval
