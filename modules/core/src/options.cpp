#include "evermap/core/options.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/text.h"

namespace evermap::config {

std::string FormatNumber(double value) {
  char buf[64];  // the longest shortest-form double is 24 characters
  const auto result = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, result.ptr);
}

std::string QuoteValue(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (size_t i = 0; i < text.size() && i < kMaxShownBytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += {'\\', 'x', kHex[c >> 4], kHex[c & 15]};
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"" + CutSuffix(text.size());
}

namespace {
size_t EditDistance(std::string_view a, std::string_view b) {  // Levenshtein
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0]++;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({up + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

std::optional<std::string> SuggestName(const std::string& name,
                                       const std::vector<std::string>& candidates) {
  constexpr size_t kMaxLength = 64;  // longer names are not typed by hand; keeps fuzzing cheap
  std::optional<std::string> best;
  // About one typo per four characters still reads as "the same name".
  size_t best_distance = std::max<size_t>(1, name.size() / 4) + 1;
  if (name.size() > kMaxLength) return best;
  for (const std::string& c : candidates) {
    if (c == name || c.size() > kMaxLength) continue;
    const size_t d = Lower(c) == Lower(name) ? 0 : EditDistance(c, name);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

// ---------------------------------------------------------------- Range

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Range::Range(double lo, bool lo_open, double hi, bool hi_open)
    : lo_(lo), lo_open_(lo_open), hi_(hi), hi_open_(hi_open) {
  if (std::isnan(lo) || std::isnan(hi) || lo > hi) {
    throw std::logic_error("invalid Range [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
  }
}

Range Range::Any() { return Range(-kInf, true, kInf, true); }
Range Range::AtLeast(double lo) { return Range(lo, false, kInf, true); }
Range Range::GreaterThan(double lo) { return Range(lo, true, kInf, true); }
Range Range::AtMost(double hi) { return Range(-kInf, true, hi, false); }
Range Range::LessThan(double hi) { return Range(-kInf, true, hi, true); }
Range Range::Closed(double lo, double hi) { return Range(lo, false, hi, false); }
Range Range::Open(double lo, double hi) { return Range(lo, true, hi, true); }
Range Range::OpenClosed(double lo, double hi) { return Range(lo, true, hi, false); }
Range Range::ClosedOpen(double lo, double hi) { return Range(lo, false, hi, true); }

bool Range::Contains(double value) const {
  // Written so that NaN fails every comparison and is never contained.
  const bool lo_ok = lo_open_ ? value > lo_ : value >= lo_;
  const bool hi_ok = hi_open_ ? value < hi_ : value <= hi_;
  return lo_ok && hi_ok && std::isfinite(value);
}

std::string Range::Describe(std::string_view noun) const {
  std::string out(noun);
  const bool has_lo = std::isfinite(lo_);
  const bool has_hi = std::isfinite(hi_);
  if (has_lo && has_hi) {
    out += std::string(" in ") + (lo_open_ ? "(" : "[") + FormatNumber(lo_) + ", " +
           FormatNumber(hi_) + (hi_open_ ? ")" : "]");
  } else if (has_lo) {
    out += (lo_open_ ? " > " : " >= ") + FormatNumber(lo_);
  } else if (has_hi) {
    out += (hi_open_ ? " < " : " <= ") + FormatNumber(hi_);
  }
  return out;
}

// ---------------------------------------------------------------- parsing

namespace {
bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view Trim(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  return s;
}

template <class T>
std::optional<std::string> ParseNumber(std::string_view s, T& out) {
  s = Trim(s);
  if (s.empty()) return "the value is empty";
  // from_chars rejects a leading '+', but people write "+2".
  if (s.size() > 1 && s[0] == '+' &&
      (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.')) {
    s.remove_prefix(1);
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (end != s.data() + s.size() || ec == std::errc::invalid_argument) return "";
  if (ec == std::errc::result_out_of_range) {
    return std::is_integral_v<T> ? "out of the 64-bit integer range"
                                 : "out of the range of a double";
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(out)) return "must be finite";
  }
  return std::nullopt;
}
}  // namespace

std::optional<std::string> ParseDouble(std::string_view text, double& out) {
  return ParseNumber(text, out);
}

std::optional<std::string> ParseInt(std::string_view text, int64_t& out) {
  return ParseNumber(text, out);
}

std::optional<std::string> ParseBool(std::string_view text, bool& out) {
  const std::string word = Lower(Trim(text));
  const bool is_true = word == "true" || word == "yes" || word == "on" || word == "1";
  const bool is_false = word == "false" || word == "no" || word == "off" || word == "0";
  if (!is_true && !is_false) return word.empty() ? "the value is empty" : "";
  out = is_true;
  return std::nullopt;
}

std::optional<std::string> ParseDoubleList(std::string_view text, const Range& each,
                                           std::vector<double>& out) {
  out.clear();
  text = Trim(text);
  if (text.empty()) return std::nullopt;
  // Commas split the text into parts (none may be empty, so "1," fails);
  // whitespace splits each part into numbers.
  while (true) {
    const size_t comma = text.find(',');
    std::string_view part = Trim(text.substr(0, comma));
    if (part.empty()) return "element " + std::to_string(out.size() + 1) + " is empty";
    while (!part.empty()) {
      const std::string_view token = part.substr(0, part.find_first_of(" \t\r\n\v\f"));
      part = Trim(part.substr(token.size()));
      const std::string what =
          "element " + std::to_string(out.size() + 1) + " " + QuoteValue(token);
      double x = 0;
      if (auto why = ParseNumber(token, x)) {
        return what + (why->empty() ? " is not a number" : ": " + *why);
      }
      if (!each.Contains(x)) return what + " is out of range";
      out.push_back(x);
    }
    if (comma == std::string_view::npos) return std::nullopt;
    text.remove_prefix(comma + 1);
  }
}

// ---------------------------------------------------------------- errors

void ThrowInvalidOptions(const IniSection& section, const std::string& message) {
  ThrowInvalidOptions(section.Where(), message);
}

void ThrowInvalidOptions(const std::string& where, const std::string& message) {
  throw ConfigError(where + ": " + message);
}

}  // namespace evermap::config
