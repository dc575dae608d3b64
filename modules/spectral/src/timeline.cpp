#include "evermap/spectral/timeline.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/text_lines.h"

namespace evermap::spectral {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// A number in messages: shortest %g form ("1e+308", "0.5", "nan").
std::string Num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

// Parses a whole token as a finite double.
bool ParseNumber(std::string_view token, double& out) {
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

[[noreturn]] void BadLine(const std::string& source, size_t line, std::string_view text,
                          const std::string& expected) {
  throw DataError(source + ":" + std::to_string(line) + ": \"" + ShownText(text) +
                  "\": expected " + expected);
}

// Regular grid check with a tolerance relative to the period.
std::optional<double> DetectGrid(const std::vector<double>& t) {
  if (t.size() < 2) return std::nullopt;
  const double period = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(period > 0)) return std::nullopt;
  for (size_t i = 0; i < t.size(); ++i) {
    const double expected = t.front() + period * static_cast<double>(i);
    if (std::abs(t[i] - expected) > 1e-6 * period + 1e-9 * std::abs(expected)) return std::nullopt;
  }
  return period;
}

// Parses one line at a time (ParseTimeline feeds a string, ReadTimeline a
// file as it is read).
class TimelineParser {
 public:
  TimelineParser(std::string source, const TimelineFormat& format, const TimelineLimits& limits)
      : source_(std::move(source)), format_(format), limits_(limits), per_line_(format.sample_period_s.has_value()) {
    if (per_line_ && !(*format.sample_period_s > 0 && *format.sample_period_s <= limits.max_sample_period_s)) {
      throw UsageError("sample period " + Num(*format.sample_period_s) + " s: expected a number in (0, " +
                       Num(limits.max_sample_period_s) + "] seconds");
    }
    if (!(std::abs(format.t0_s) <= limits.max_abs_time_s)) {
      throw UsageError("t0 " + Num(format.t0_s) + " s: expected a finite time within ±" +
                       Num(limits.max_abs_time_s) + " s");
    }
    expected_ = per_line_ ? "one state per line: 0, 1, a probability in [0, 1], or ? for unknown"
                          : "\"t s\": time in seconds and a state 0, 1 or a probability in [0, 1]";
  }

  // One line without its '\n'; line numbers start at 1.
  void Add(std::string_view raw, size_t line_no) {
    std::string_view line = raw;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = Trim(line);
    if (line.empty()) return;

    double t = 0.0;
    std::string_view state_token = line;
    if (!per_line_) {
      const size_t gap = line.find_first_of(" \t,");
      if (gap == std::string_view::npos) BadLine(source_, line_no, raw, expected_);
      if (!ParseNumber(line.substr(0, gap), t)) BadLine(source_, line_no, raw, expected_);
      if (!(std::abs(t) <= limits_.max_abs_time_s)) {
        BadLine(source_, line_no, raw, "a time within ±" + Num(limits_.max_abs_time_s) + " s");
      }
      state_token = Trim(line.substr(gap + 1));
      if (!state_token.empty() && state_token.front() == ',') state_token = Trim(state_token.substr(1));
      if (!tl_.times_s.empty() && !(t > tl_.times_s.back())) {
        BadLine(source_, line_no, raw,
                "times that strictly increase (previous time " + std::to_string(tl_.times_s.back()) + ")");
      }
    } else {
      t = format_.t0_s + *format_.sample_period_s * static_cast<double>(tl_.times_s.size());
      if (!(std::abs(t) <= limits_.max_abs_time_s)) {
        BadLine(source_, line_no, raw,
                "at most as many samples as fit within ±" + Num(limits_.max_abs_time_s) +
                    " s at this sample period (this one is at " + Num(t) + " s)");
      }
    }
    double value = 0.0;
    if (per_line_ && state_token == "?") {
      value = std::numeric_limits<double>::quiet_NaN();
    } else if (!ParseNumber(state_token, value) || value < 0.0 || value > 1.0) {
      BadLine(source_, line_no, raw, expected_);
    }
    if (value != 0.0 && value != 1.0 && !std::isnan(value)) tl_.binary = false;
    tl_.times_s.push_back(t);
    tl_.values.push_back(value);
  }

  Timeline Finish() {
    if (tl_.times_s.empty()) {
      throw DataError(source_ + ": no samples (the input is empty or holds only comments and blank lines); "
                      "expected " + expected_);
    }
    if (per_line_) {
      tl_.sample_period_s = format_.sample_period_s;
      tl_.t0_s = format_.t0_s;
    } else {
      tl_.sample_period_s = DetectGrid(tl_.times_s);
      tl_.t0_s = tl_.times_s.front();
    }
    return std::move(tl_);
  }

  // What the bounded line reader (core/text_lines.h) reports in its messages.
  TextSource Source() const { return {"a timeline", expected_, ""}; }

 private:
  std::string source_;
  TimelineFormat format_;
  TimelineLimits limits_;
  bool per_line_;
  std::string expected_;
  Timeline tl_;
};

}  // namespace

Timeline ParseTimeline(std::string_view text, const std::string& source, const TimelineFormat& format,
                       const TimelineLimits& limits) {
  TimelineParser parser(source, format, limits);
  ForEachTextLine(text, source, limits, parser.Source(),
                  [&](std::string_view line, size_t line_no) { parser.Add(line, line_no); });
  return parser.Finish();
}

Timeline ReadTimeline(const std::string& path, const TimelineFormat& format, const TimelineLimits& limits) {
  TimelineParser parser(path, format, limits);  // option errors before opening anything
  ReadTextLines(path, limits, parser.Source(),
                [&](std::string_view line, size_t line_no) { parser.Add(line, line_no); });
  return parser.Finish();
}

std::vector<double> ReadQueryTimes(const std::string& path, const TimelineLimits& limits) {
  const std::string expected = "one finite time in seconds within ±" + Num(limits.max_abs_time_s) + " s per line";
  std::vector<double> times;
  ReadTextLines(path, limits, {"a list of times", expected, "a text file of times"}, [&](std::string_view raw, size_t line_no) {
    std::string_view line = raw;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = Trim(line);
    if (line.empty()) return;
    double t = 0.0;
    if (!ParseNumber(line, t) || !(std::abs(t) <= limits.max_abs_time_s)) BadLine(path, line_no, raw, expected);
    times.push_back(t);
  });
  if (times.empty()) {
    throw DataError(path + ": no times (the input is empty or holds only comments and blank lines); expected " +
                    expected);
  }
  return times;
}

}  // namespace evermap::spectral
