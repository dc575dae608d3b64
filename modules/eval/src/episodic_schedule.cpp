#include "evermap/eval/episodic_schedule.h"

#include <cmath>
#include <random>

#include "evermap/core/error.h"

namespace evermap::eval {
namespace {

constexpr Ticks kDay = 86400 * kTicksPerSecond;

// 0 = Monday ... 6 = Sunday, for a time in UTC (1970-01-01 was a Thursday).
int Weekday(Ticks t) {
  const int64_t days = (t - kUnixEpochTicks) / kDay;
  return static_cast<int>(((days % 7) + 7 + 3) % 7);
}

}  // namespace

std::optional<std::string> EpisodicSchedule::Validate() const {
  if ((start - kUnixEpochTicks) % kDay != 0) return "start " + FormatIsoUtc(start) + " is not midnight UTC";
  if (Weekday(start) != 0) return "start " + FormatIsoUtc(start) + " is not a Monday";
  if (weeks < 1 || weeks > 104) return "weeks = " + std::to_string(weeks) + ": must be in 1..104";
  if (runs < 1 || runs > 5 * weeks) {
    return "runs = " + std::to_string(runs) + ": must be in 1.." + std::to_string(5 * weeks) +
           " (one per weekday of " + std::to_string(weeks) + " weeks)";
  }
  if (!(teach_hour >= 0 && teach_hour < first_hour)) return "teach_hour must be in [0, first_hour)";
  if (!(first_hour < last_hour && last_hour <= 23.0)) return "first_hour < last_hour <= 23 required";
  return std::nullopt;
}

Ticks TeachTime(const EpisodicSchedule& s) { return s.start + SecondsToTicks(s.teach_hour * 3600.0); }

std::vector<Ticks> RunTimes(const EpisodicSchedule& s) {
  if (auto e = s.Validate()) throw UsageError("episodic schedule: " + *e);
  std::vector<Ticks> weekdays;
  for (int day = 0; day < 7 * s.weeks; ++day) {
    if (day % 7 < 5) weekdays.push_back(s.start + day * kDay);
  }
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> hour(s.first_hour, s.last_hour);
  std::vector<Ticks> times;
  for (int i = 0; i < s.runs; ++i) {
    const size_t day = static_cast<size_t>(static_cast<int64_t>(i) * static_cast<int64_t>(weekdays.size()) / s.runs);
    const double minutes = std::floor(hour(rng) * 60.0);
    times.push_back(weekdays[day] + SecondsToTicks(minutes * 60.0));
  }
  return times;
}

}  // namespace evermap::eval
