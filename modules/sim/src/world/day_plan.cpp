#include "world/day_plan.h"

#include <algorithm>

#include "world/hashing.h"

namespace evermap::sim::world {

namespace {

constexpr Ticks kMinute = 60 * kTicksPerSecond;

// Uniform jitter in [-max_min, +max_min] minutes, whole seconds.
Ticks Jitter(std::uint64_t h, double max_min) { return HoursToTicks(Signed(h) * max_min / 60.0); }

PersonDay PlanPerson(const WorldConfig& c, const Calendar& cal, std::int64_t day, int k) {
  PersonDay pd;
  const std::uint64_t seed = c.world.seed;
  if (!cal.IsWorkday(day)) return pd;
  if (Unit(Hash(seed, Purpose::kAbsent, {k, day})) < c.people.absence_probability) return pd;
  const PeopleOptions& p = c.people;
  Ticks arrive = cal.At(day, p.work_start_h) +
                 Jitter(Hash(seed, Purpose::kArrival, {k, day}), p.arrival_jitter_min);
  const Ticks lunch_out = cal.At(day, p.lunch_start_h) +
                          Jitter(Hash(seed, Purpose::kLunchOut, {k, day}), p.lunch_jitter_min);
  const Ticks lunch_back = cal.At(day, p.lunch_end_h) +
                           Jitter(Hash(seed, Purpose::kLunchBack, {k, day}), p.lunch_jitter_min);
  const Ticks leave = cal.At(day, p.work_end_h) +
                      Jitter(Hash(seed, Purpose::kLeave, {k, day}), p.arrival_jitter_min);
  const MeetingOptions& m = c.meeting;
  const bool meets = cal.Weekday(day) == m.weekday && k < m.attendees;
  if (!meets) {
    pd.segments = {{{arrive, lunch_out}, -1}, {{lunch_back, leave}, -1}};
  } else {
    // The meeting ends before lunch (validated): desk, meeting, desk, lunch.
    const Ticks ms = cal.At(day, m.start_h), me = cal.At(day, m.end_h);
    arrive = std::min(arrive, ms - 10 * kMinute);
    pd.segments = {
        {{arrive, ms}, -1}, {{ms, me}, k}, {{me, lunch_out}, -1}, {{lunch_back, leave}, -1}};
  }
  std::erase_if(pd.segments, [](const Segment& s) { return s.when.begin >= s.when.end; });
  const Interval whole{pd.segments.front().when.begin, pd.segments.back().when.end};
  if (Unit(Hash(seed, Purpose::kLaptop, {k, day})) < p.laptop_probability) pd.laptop = whole;
  if (Unit(Hash(seed, Purpose::kBag, {k, day})) < p.bag_probability) pd.bag = whole;
  if (Unit(Hash(seed, Purpose::kMug, {k, day})) < p.mug_probability) {
    const Ticks delay =
        HoursToTicks((10.0 + 80.0 * Unit(Hash(seed, Purpose::kMugDelay, {k, day}))) / 60.0);
    pd.mug = Interval{whole.begin + delay, cal.At(day, c.cleaning.start_h)};
  }
  return pd;
}

// Union of intervals as sorted, disjoint, non-touching intervals.
std::vector<Interval> Union(std::vector<Interval> v) {
  std::sort(v.begin(), v.end(),
            [](const Interval& a, const Interval& b) { return a.begin < b.begin; });
  std::vector<Interval> out;
  for (const Interval& i : v) {
    if (i.begin >= i.end) continue;
    if (!out.empty() && i.begin <= out.back().end) {
      out.back().end = std::max(out.back().end, i.end);
    } else {
      out.push_back(i);
    }
  }
  return out;
}

}  // namespace

bool PersonDay::Present(Ticks t) const { return SeatAt(t) != -2; }

int PersonDay::SeatAt(Ticks t) const {
  for (const Segment& s : segments) {
    if (s.when.Contains(t)) return s.seat;
  }
  return -2;
}

DayPlan PlanDay(const WorldConfig& c, const Calendar& cal, std::int64_t day) {
  DayPlan plan;
  plan.day = day;
  plan.workday = cal.IsWorkday(day);
  for (int k = 0; k < c.people.count; ++k) plan.people.push_back(PlanPerson(c, cal, day, k));
  if (!plan.workday) return plan;
  const Ticks quarter = 15 * kMinute;
  if (cal.Weekday(day) == c.meeting.weekday && c.meeting.extra_chairs > 0) {
    plan.meeting_chairs =
        Interval{cal.At(day, c.meeting.start_h) - quarter, cal.At(day, c.meeting.end_h) + quarter};
  }
  const Interval cleaning{cal.At(day, c.cleaning.start_h), cal.At(day, c.cleaning.end_h)};
  plan.cart = cleaning;
  plan.chairs_pushed_in = cleaning.end;
  plan.entrance_open =
      Interval{cal.At(day, c.doors.entrance_open_h), cal.At(day, c.doors.entrance_close_h)};
  plan.storeroom_open =
      Interval{cal.At(day, c.doors.storeroom_open_h), cal.At(day, c.doors.storeroom_close_h)};
  plan.lamps_on =
      Union({{cal.At(day, c.lighting.lamps_on_h), cal.At(day, c.lighting.lamps_off_h)}, cleaning});
  return plan;
}

}  // namespace evermap::sim::world
