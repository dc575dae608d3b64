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
//
// Bounded input (TimelineLimits, core/text_lines.h): the file is read in
// chunks and parsed as it comes, so an endless or huge stream (/dev/zero, a
// runaway pipe) stops at the first line longer than max_line_bytes or once
// max_bytes were read, with an error naming the file (and the line). Times must be finite and
// within ±max_abs_time_s (about ±3170 years around the time origin); a grid
// needs a finite sample period in (0, max_sample_period_s] and a finite t0
// in range (UsageError otherwise: they come from the command line). A
// timeline without any sample (empty, or only comments and blank lines) is a
// DataError: no model can be fitted from it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/core/text_lines.h"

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

// max_bytes and max_line_bytes: the text budget of every text reader
// (core/text_lines.h), 1 GiB and 4096 bytes by default.
struct TimelineLimits : TextLimits {
  double max_abs_time_s = 1e11;
  double max_sample_period_s = 1e9;  // about 31.7 years
};

Timeline ParseTimeline(std::string_view text, const std::string& source,
                       const TimelineFormat& format, const TimelineLimits& limits = {});
// Reads and parses a file as it is read (IoError if unreadable).
Timeline ReadTimeline(const std::string& path, const TimelineFormat& format,
                      const TimelineLimits& limits = {});

// The query times of `spectral predict --times`: one time in seconds per
// line, '#' comments and blank lines allowed, each finite and within
// ±limits.max_abs_time_s, under the text budget of `limits`. DataError
// naming the file and line otherwise, or if the file holds no time.
std::vector<double> ReadQueryTimes(const std::string& path, const TimelineLimits& limits = {});

}  // namespace evermap::spectral
