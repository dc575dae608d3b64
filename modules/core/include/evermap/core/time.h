// Time in evermap: integer ticks of 100 ns, the resolution of
// mrpt::Clock::time_point, so observation stamps convert without loss.
//
// Two epochs appear in practice: MRPT's clock counts ticks since
// 1601-01-01T00:00Z (the Windows FILETIME epoch it inherited) and users write
// UTC calendar times. This header converts between them and to seconds.
// Models never store epoch seconds as doubles; they keep double seconds
// relative to a local origin (see TicksToSeconds).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace evermap {

// 100 ns ticks since 1601-01-01T00:00:00Z, numerically equal to
// mrpt::Clock::time_point::time_since_epoch().count().
using Ticks = int64_t;

inline constexpr int64_t kTicksPerSecond = 10'000'000;

// Ticks between 1601-01-01 and 1970-01-01 (the Unix epoch).
inline constexpr int64_t kUnixEpochTicks = 116'444'736'000'000'000;

// Seconds in an interval of ticks (double precision; exact for intervals up
// to ~28 years at 100 ns resolution).
constexpr double TicksToSeconds(Ticks delta) {
  return static_cast<double>(delta) / static_cast<double>(kTicksPerSecond);
}

// Ticks in an interval of seconds, rounded to the nearest tick.
Ticks SecondsToTicks(double seconds);

// Parses an ISO-8601 UTC date/time as users type it on the command line:
// "2026-11-02", "2026-11-02T08:00", "2026-11-02T08:00:30", optional
// fractional seconds and an optional trailing "Z". Throws evermap::UsageError
// naming the text and the expected form when it does not parse or is not a
// valid calendar date.
Ticks ParseIsoUtc(std::string_view text);

// Formats ticks as "YYYY-MM-DDTHH:MM:SS.mmmZ" (UTC, milliseconds).
std::string FormatIsoUtc(Ticks t);

}  // namespace evermap
