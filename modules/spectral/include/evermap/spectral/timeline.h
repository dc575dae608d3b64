// Text timelines: the input of `evermap spectral fit/eval`.
//
// Two forms, one per line, '#' starts a comment, blank lines are ignored:
//   - "t s": time in seconds and the state, 0/1 or a probability in [0, 1];
//     lines may come in any order of time only if `allow_unordered` is set,
//     otherwise times must strictly increase (a repeated or backwards time
//     is almost always a mistake in the file);
//   - "s": one state per line on a regular grid, given a sample period (and
//     t0); "?" marks an unknown sample, which is a gap, never a 0.
// A malformed line is a DataError naming the file, the line number, the text
// and what was expected.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace evermap::spectral {

struct Timeline {
  std::vector<double> times_s;  // one per sample
  std::vector<double> values;   // in [0, 1]; NaN = unknown (one-per-line form only)
  bool binary = true;           // every known value is exactly 0 or 1
  // Set when the samples lie on a regular grid t0 + i·period (always for the
  // one-per-line form; detected for "t s" lines).
  std::optional<double> sample_period_s;
  double t0_s = 0.0;

  size_t size() const { return times_s.size(); }
};

struct TimelineFormat {
  // Given: the file has one state per line on this grid.
  std::optional<double> sample_period_s;
  double t0_s = 0.0;
};

Timeline ParseTimeline(std::string_view text, const std::string& source,
                       const TimelineFormat& format);
// Reads and parses a file (IoError if unreadable).
Timeline ReadTimeline(const std::string& path, const TimelineFormat& format);

}  // namespace evermap::spectral
