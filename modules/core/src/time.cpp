#include "evermap/core/time.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "evermap/core/error.h"
#include "evermap/core/text.h"

namespace evermap {
namespace {

[[noreturn]] void BadTime(std::string_view text, std::string_view why) {
  throw UsageError("invalid time \"" + ShownText(text) + "\": " + std::string(why) +
                   " (expected UTC like 2026-11-02T08:00[:SS[.fff]][Z])");
}

// Reads exactly `digits` decimal digits at text[pos].
int ReadFixed(std::string_view text, size_t pos, size_t digits) {
  if (pos + digits > text.size()) BadTime(text, "too short");
  int value = 0;
  const char* first = text.data() + pos;
  auto [ptr, ec] = std::from_chars(first, first + digits, value);
  if (ec != std::errc() || ptr != first + digits) BadTime(text, "expected digits");
  return value;
}

void Expect(std::string_view text, size_t pos, char c) {
  if (pos >= text.size() || text[pos] != c) {
    BadTime(text, std::string("expected '") + c + "' at position " + std::to_string(pos + 1));
  }
}

}  // namespace

Ticks SecondsToTicks(double seconds) {
  return static_cast<Ticks>(std::llround(seconds * static_cast<double>(kTicksPerSecond)));
}

Ticks ParseIsoUtc(std::string_view text) {
  using namespace std::chrono;
  const int y = ReadFixed(text, 0, 4);
  Expect(text, 4, '-');
  const int mo = ReadFixed(text, 5, 2);
  Expect(text, 7, '-');
  const int d = ReadFixed(text, 8, 2);
  const year_month_day ymd{year{y}, month{static_cast<unsigned>(mo)},
                           day{static_cast<unsigned>(d)}};
  if (!ymd.ok()) BadTime(text, "not a calendar date");

  int hh = 0, mm = 0, ss = 0;
  int64_t frac_ticks = 0;
  size_t pos = 10;
  if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ')) {
    hh = ReadFixed(text, pos + 1, 2);
    Expect(text, pos + 3, ':');
    mm = ReadFixed(text, pos + 4, 2);
    pos += 6;
    if (pos < text.size() && text[pos] == ':') {
      ss = ReadFixed(text, pos + 1, 2);
      pos += 3;
      if (pos < text.size() && text[pos] == '.') {
        ++pos;
        int64_t scale = kTicksPerSecond / 10;
        const size_t start = pos;
        while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') {
          frac_ticks += (text[pos] - '0') * scale;
          scale /= 10;
          ++pos;
        }
        if (pos == start) BadTime(text, "expected digits after '.'");
      }
    }
    if (hh > 23 || mm > 59 || ss > 59) BadTime(text, "hour, minute or second out of range");
  }
  if (pos < text.size() && text[pos] == 'Z') ++pos;
  if (pos != text.size()) BadTime(text, "unexpected trailing text");

  const int64_t days = sys_days(ymd).time_since_epoch().count();
  const int64_t unix_seconds = days * 86400 + hh * 3600 + mm * 60 + ss;
  return kUnixEpochTicks + unix_seconds * kTicksPerSecond + frac_ticks;
}

std::string FormatIsoUtc(Ticks t) {
  using namespace std::chrono;
  const int64_t unix_ticks = t - kUnixEpochTicks;
  int64_t secs = unix_ticks / kTicksPerSecond;
  int64_t rem = unix_ticks % kTicksPerSecond;
  if (rem < 0) {
    rem += kTicksPerSecond;
    --secs;
  }
  int64_t days = secs / 86400;
  int64_t sod = secs % 86400;
  if (sod < 0) {
    sod += 86400;
    --days;
  }
  const year_month_day ymd{sys_days{std::chrono::days{days}}};
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ", int(ymd.year()),
                unsigned(ymd.month()), unsigned(ymd.day()), int(sod / 3600), int(sod / 60 % 60),
                int(sod % 60), int(rem / 10'000));
  return buf;
}

}  // namespace evermap
