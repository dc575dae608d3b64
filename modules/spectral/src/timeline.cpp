#include "evermap/spectral/timeline.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/text.h"

namespace evermap::spectral {
namespace {

constexpr uint64_t kMaxTimelineBytes = uint64_t{4} << 30;

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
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
  std::string shown(text.substr(0, 80));
  throw DataError(source + ":" + std::to_string(line) + ": \"" + Printable(shown) +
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

}  // namespace

Timeline ParseTimeline(std::string_view text, const std::string& source,
                       const TimelineFormat& format) {
  Timeline tl;
  const bool per_line = format.sample_period_s.has_value();
  if (per_line && !(*format.sample_period_s > 0 && std::isfinite(*format.sample_period_s))) {
    throw UsageError("sample period must be a positive number of seconds");
  }
  const char* expected =
      per_line ? "one state per line: 0, 1, a probability in [0, 1], or ? for unknown"
               : "\"t s\": time in seconds and a state 0, 1 or a probability in [0, 1]";
  size_t line_no = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    std::string_view line = raw;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    line = Trim(line);
    if (line.empty()) continue;

    double t = 0.0;
    std::string_view state_token = line;
    if (!per_line) {
      const size_t gap = line.find_first_of(" \t,");
      if (gap == std::string_view::npos) BadLine(source, line_no, raw, expected);
      if (!ParseNumber(line.substr(0, gap), t)) BadLine(source, line_no, raw, expected);
      state_token = Trim(line.substr(gap + 1));
      if (!state_token.empty() && state_token.front() == ',') state_token = Trim(state_token.substr(1));
      if (!tl.times_s.empty() && !(t > tl.times_s.back())) {
        BadLine(source, line_no, raw,
                "times that strictly increase (previous time " +
                    std::to_string(tl.times_s.back()) + ")");
      }
    } else {
      t = format.t0_s + *format.sample_period_s * static_cast<double>(tl.times_s.size());
    }
    double value = 0.0;
    if (per_line && state_token == "?") {
      value = std::numeric_limits<double>::quiet_NaN();
    } else if (!ParseNumber(state_token, value) || value < 0.0 || value > 1.0) {
      BadLine(source, line_no, raw, expected);
    }
    if (value != 0.0 && value != 1.0 && !std::isnan(value)) tl.binary = false;
    tl.times_s.push_back(t);
    tl.values.push_back(value);
  }
  if (per_line) {
    tl.sample_period_s = format.sample_period_s;
    tl.t0_s = format.t0_s;
  } else {
    tl.sample_period_s = DetectGrid(tl.times_s);
    tl.t0_s = tl.times_s.empty() ? 0.0 : tl.times_s.front();
  }
  return tl;
}

Timeline ReadTimeline(const std::string& path, const TimelineFormat& format) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path, kMaxTimelineBytes);
  return ParseTimeline(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                       path, format);
}

}  // namespace evermap::spectral
