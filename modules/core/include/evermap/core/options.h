// The options pattern: how every evermap component takes its settings.
//
// Each component has one plain struct of options with in-code defaults, a
// static FromConfig(const IniSection&) beside it that reads the keys (with a
// Range per numeric key, so a bad value is reported with file, section and
// key), and a Validate() that checks the whole struct - cross-field rules
// too - and returns a message naming field, value and violated rule. Validate()
// also guards options built in code (tests, command-line overrides), which
// never went through FromConfig.
//
//   struct PlacementOptions {
//     double spacing_m = 2.0;
//     double min_gap_m = 0.5;
//     double heading_rad = 0.0;
//     std::string mode = "grid";
//
//     static PlacementOptions FromConfig(const config::IniSection& s) {
//       PlacementOptions o;
//       o.spacing_m = s.GetDouble("spacing_m", o.spacing_m, config::Range::OpenClosed(0, 100));
//       o.min_gap_m = s.GetDouble("min_gap_m", o.min_gap_m, config::Range::NonNegative());
//       o.heading_rad = s.GetAngleDeg("heading_deg", 0.0, config::Range::Closed(-180, 180));
//       o.mode = s.GetChoice("mode", {"grid", "free"}, o.mode);
//       return o;
//     }
//     std::optional<std::string> Validate() const {
//       return config::Validator()
//           .CheckRange("spacing_m", spacing_m, config::Range::OpenClosed(0, 100))
//           .Check(min_gap_m < spacing_m, "min_gap_m", min_gap_m, "must be < spacing_m")
//           .Error();
//     }
//   };
//   auto opts = config::LoadOptions<PlacementOptions>(ini.Section("placement"));
//
// LoadOptions() runs FromConfig() then Validate() and throws a ConfigError
// "<file> [section]: min_gap_m = 3: must be < spacing_m".
//
// Components do not write the two functions out like this: they declare
// each key once in an OptionTable (option_table.h) - key, member, Range,
// unit - from which FromConfig reads (defaults: the struct's initialisers)
// and Validate checks every range; Validate adds only the cross-field rules.
// The example shows what such a table stands for.
//
// This header also holds the value vocabulary that ini.h and Validate()
// share, so a rule is stated and reported the same way everywhere: Range,
// the strict Parse*() functions, and the FormatNumber / QuoteValue /
// SuggestName message helpers. None of it depends on MRPT or on a file.
#pragma once

#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace evermap::config {

class IniSection;  // ini.h

// Shortest text that reads back as the same double ("0.1", "100", "1e+300").
std::string FormatNumber(double value);

// `text` in double quotes for a message, with '"', '\' and control bytes
// escaped and cut like ShownText (text.h): at most kMaxShownBytes bytes,
// then "… (N bytes)" after the closing quote (values may come from any file).
std::string QuoteValue(std::string_view text);

// The candidate most similar to `name` (same letters ignoring case, or a
// small edit distance) for a "did you mean" hint, if any is close enough.
std::optional<std::string> SuggestName(const std::string& name,
                                       const std::vector<std::string>& candidates);

// An interval of allowed values for a number; bounds may be infinite.
// Constructing one with NaN bounds or lo > hi throws std::logic_error.
class Range {
 public:
  static Range Any();                   // every finite number
  static Range AtLeast(double lo);      // [lo, inf)
  static Range GreaterThan(double lo);  // (lo, inf)
  static Range AtMost(double hi);       // (-inf, hi]
  static Range LessThan(double hi);     // (-inf, hi)
  static Range Positive() { return GreaterThan(0.0); }
  static Range NonNegative() { return AtLeast(0.0); }
  static Range Closed(double lo, double hi);      // [lo, hi]
  static Range Open(double lo, double hi);        // (lo, hi)
  static Range OpenClosed(double lo, double hi);  // (lo, hi]
  static Range ClosedOpen(double lo, double hi);  // [lo, hi)
  static Range Between(double lo, double hi) { return Closed(lo, hi); }

  // False for NaN and for values outside the interval.
  bool Contains(double value) const;
  // "<noun>", "<noun> > 0", "<noun> <= 5", "<noun> in (0, 100]".
  std::string Describe(std::string_view noun = "a number") const;
  // The same interval in other units: both bounds mapped through `convert`,
  // which must be increasing (degrees to radians, say) and keep infinities.
  template <class Convert>
  Range Converted(Convert convert) const {
    return Range(convert(lo_), lo_open_, convert(hi_), hi_open_);
  }

 private:
  Range(double lo, bool lo_open, double hi, bool hi_open);
  double lo_;
  bool lo_open_;
  double hi_;
  bool hi_open_;
};

// Strict parsing of user-typed values, shared by the INI getters and any
// other source of settings. Each parses the whole `text` (surrounding
// whitespace ignored) and returns nullopt on success; on failure it returns
// the reason, which is "" when the text simply is not of the right kind.
//  - ParseDouble: finite decimal ("-1.5", "+2", "3e-4"); rejects "", "12xyz",
//    "nan", "inf", hex and overflow ("1e400").
//  - ParseInt: decimal integer literal fitting int64; "3.5", "1e3" fail.
//  - ParseBool: true/false, yes/no, on/off, 1/0, case-insensitive.
//  - ParseDoubleList: numbers separated by commas and/or whitespace, each
//    in `each`; "" is the empty list, empty elements ("1,,2") fail.
std::optional<std::string> ParseDouble(std::string_view text, double& out);
std::optional<std::string> ParseInt(std::string_view text, int64_t& out);
std::optional<std::string> ParseBool(std::string_view text, bool& out);
std::optional<std::string> ParseDoubleList(std::string_view text, const Range& each,
                                           std::vector<double>& out);

namespace internal {
// Text of a field value for Validator messages: numbers as FormatNumber,
// bools as true/false, strings quoted, containers as "[a, b]".
template <class T>
std::string FormatValue(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    return FormatNumber(static_cast<double>(value));
  } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
    return QuoteValue(value);
  } else {
    static_assert(
        requires { std::begin(value); }, "Validator cannot print this type");
    std::string out = "[";
    for (const auto& element : value) {
      out += (out.size() > 1 ? ", " : "") + FormatValue(element);
    }
    return out + "]";
  }
}
}  // namespace internal

// Keeps the first violated rule, so Validate() can be one chained
// expression; later checks are skipped once one has failed (they often
// depend on the earlier fields being sane).
class Validator {
 public:
  // Records "<field> = <value>: <rule>" unless `ok` (or an earlier failure).
  template <class T>
  Validator& Check(bool ok, std::string_view field, const T& value, std::string_view rule) {
    if (!ok && !error_) {
      error_ = std::string(field) + " = " + internal::FormatValue(value) + ": " + std::string(rule);
    }
    return *this;
  }
  // Check() with the rule "must be <range.Describe()>".
  Validator& CheckRange(std::string_view field, double value, const Range& range) {
    return error_ ? *this
                  : Check(range.Contains(value), field, value, "must be " + range.Describe());
  }
  // The first violation, or nullopt if every check passed.
  const std::optional<std::string>& Error() const { return error_; }

 private:
  std::optional<std::string> error_;
};

// Throws ConfigError "<section.Where()>: <message>".
[[noreturn]] void ThrowInvalidOptions(const IniSection& section, const std::string& message);
// Throws ConfigError "<where>: <message>" (options not read from a file).
[[noreturn]] void ThrowInvalidOptions(const std::string& where, const std::string& message);

// Options::FromConfig(section), then Validate(); ConfigError naming the
// file and section if validation fails. Options must provide
//   static Options FromConfig(const IniSection&);
//   std::optional<std::string> Validate() const;
template <class Options>
Options LoadOptions(const IniSection& section) {
  Options options = Options::FromConfig(section);
  if (auto error = options.Validate()) ThrowInvalidOptions(section, *error);
  return options;
}

// For options built in code: throws ConfigError "<where>: <message>".
template <class Options>
void ThrowIfInvalid(const Options& options, const std::string& where) {
  if (auto error = options.Validate()) ThrowInvalidOptions(where, *error);
}

}  // namespace evermap::config
