// Options declared once: one table per options struct drives both reading
// (FromConfig) and checking (Validate), so a key, its range and its unit are
// written in exactly one place.
//
// A table lists the struct's INI keys in reading order. Each entry names the
// key, the member it fills and the rule the value obeys (a Range, or the
// allowed names of a choice) and, where the file and the code use different
// units, the conversion:
//
//   struct PlacementOptions {            // placement.h
//     double spacing_m = 2.0;
//     double heading_rad = 0.0;
//     int max_nodes = 1000;
//     Mode mode = Mode::kGrid;
//     ...
//   };
//
//   const OptionTable<PlacementOptions>& Table() {      // placement.cpp
//     static const OptionTable<PlacementOptions> table = {
//         Number("spacing_m", &PlacementOptions::spacing_m, Range::OpenClosed(0, 100)),
//         Angle("heading_deg", &PlacementOptions::heading_rad, Range::Closed(-180, 180)),
//         Integer("max_nodes", &PlacementOptions::max_nodes, Range::Positive()),
//         Choice("mode", &PlacementOptions::mode, {{"grid", Mode::kGrid}, {"free", Mode::kFree}}),
//     };
//     return table;
//   }
//   PlacementOptions PlacementOptions::FromConfig(const IniSection& s) {
//     return ReadOptions(s, Table());
//   }
//   std::optional<std::string> PlacementOptions::Validate() const {
//     return ValidateOptions(*this, Table())        // every entry's rule, in table order
//         .Check(min_gap_m < spacing_m, "min_gap_m", min_gap_m, "must be < spacing_m")
//         .Error();                                 // then the cross-field rules
//   }
//
// Reading (ReadOptions): starts from `defaults` - by default the struct's own
// member initialisers, so no default is ever written a second time - and
// reads every key the section has, with the IniSection getter of the entry's
// kind; the getters' messages ("<file> [section] key = "12xyz": expected a
// number in (0, 100]") and their consumption tracking are unchanged. A
// default that breaks its own entry's rule is a programming error
// (std::logic_error naming the key), as for the getters. ReadRequiredOptions
// instead requires every key (the getters' "missing required key" error).
//
// Checking (ValidateOptions): a Validator that has checked every entry in
// table order, reporting "<field> = <value>: must be <range>" (Validator's
// CheckRange format); chain the cross-field rules after it. Once a value has
// been read through the table its entry's check passes, so for options read
// from a file only the cross-field rules can fail.
//
// Units. Angle(): the key ends in "_deg" and holds degrees; the member holds
// radians and is named like the key with "_rad" for "_deg" (the name Validate
// reports); the Range is written in degrees and converted exactly as
// IniSection::GetAngleDeg converts values, so a value on a bound in the file
// is on the bound in code. Scaled(): any other unit pair, member = INI value
// * scale (e.g. deg/s in the file, rad/s in code), field named explicitly.
//
// Entries the kinds below do not cover (a value that spans several keys, a
// parsed date) are Custom(): their own read and check functions, still in
// table order so keys are read and reported in a fixed order.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::config {

// Whether ReadOptions leaves an absent key at its default or requires it.
enum class KeyUse { kOptional, kRequired };

// One entry of a table: the INI key (for a Custom entry, the keys it reads,
// for documentation), how to read it into an Options and how to check it.
template <class Options>
struct OptionField {
  std::string key;
  std::function<void(const IniSection&, Options&, KeyUse)> read;
  std::function<void(const Options&, Validator&)> check;  // may be empty
};

template <class Options>
using OptionTable = std::vector<OptionField<Options>>;

// Reads every entry of `table` from `section` into a copy of `defaults`;
// absent keys keep the default. ConfigError as the IniSection getters.
template <class Options>
Options ReadOptions(const IniSection& section, const OptionTable<Options>& table,
                    Options defaults = Options{}) {
  for (const OptionField<Options>& field : table) field.read(section, defaults, KeyUse::kOptional);
  return defaults;
}

// As ReadOptions, but every key of the table must be present (members the
// table does not list keep their initialisers).
template <class Options>
Options ReadRequiredOptions(const IniSection& section, const OptionTable<Options>& table) {
  Options options{};
  for (const OptionField<Options>& field : table) field.read(section, options, KeyUse::kRequired);
  return options;
}

// A Validator that has checked every entry of `table` against `options`.
template <class Options>
Validator ValidateOptions(const Options& options, const OptionTable<Options>& table) {
  Validator v;
  for (const OptionField<Options>& field : table) {
    if (field.check) field.check(options, v);
  }
  return v;
}

namespace internal {
// The conversion IniSection::GetAngleDeg applies (tested to be identical).
double AngleDegToRad(double deg);
// "<key without _deg>_rad"; std::logic_error unless `key` ends in "_deg".
std::string RadiansFieldName(const std::string& key);
// "a, b or c".
std::string DescribeNames(const std::vector<std::string_view>& names);
// Throws std::logic_error "<where>: default <message>".
[[noreturn]] void ThrowBadDefault(const std::string& where, const std::string& message);

// Reads one key with `get(section, key)` if present (or always, if
// required), after checking that the default obeys `check`.
template <class Options, class Get, class Store>
void ReadKey(const IniSection& s, Options& o, KeyUse use, const std::string& key,
             const std::function<void(const Options&, Validator&)>& check, Get get, Store store) {
  if (use == KeyUse::kOptional) {
    Validator v;
    if (check) check(o, v);
    if (v.Error()) ThrowBadDefault(s.Where(key), *v.Error());
    if (!s.Has(key)) return;
  }
  store(o, get(s, key));
}

// A field whose member is checked against one Range (in code units).
template <class Options, class Get, class Store>
OptionField<Options> RangedField(std::string key, std::function<double(const Options&)> value,
                                 std::string field, Range code_range, Get get, Store store) {
  std::function<void(const Options&, Validator&)> check =
      [field = std::move(field), value = std::move(value), code_range](const Options& o,
                                                                        Validator& v) {
        v.CheckRange(field, value(o), code_range);
      };
  auto read = [key, check, get, store](const IniSection& s, Options& o, KeyUse use) {
    ReadKey(s, o, use, key, check, get, store);
  };
  return {std::move(key), std::move(read), std::move(check)};
}
}  // namespace internal

// A number (double or float member), in `range`.
template <class Options, class Real>
OptionField<Options> Number(std::string key, Real Options::*member, Range range) {
  static_assert(std::is_floating_point_v<Real>, "Number() needs a floating-point member");
  std::string field = key;
  return internal::RangedField<Options>(
      std::move(key), [member](const Options& o) { return static_cast<double>(o.*member); },
      std::move(field), range,
      [range](const IniSection& s, const std::string& k) { return s.GetDouble(k, range); },
      [member](Options& o, double x) { o.*member = static_cast<Real>(x); });
}

// An integer member (int, int64_t, uint64_t, ...), read as an INI integer in
// `range` (which must fit the member's type).
template <class Options, class Int>
OptionField<Options> Integer(std::string key, Int Options::*member, Range range) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "Integer() needs an integer");
  std::string field = key;
  return internal::RangedField<Options>(
      std::move(key), [member](const Options& o) { return static_cast<double>(o.*member); },
      std::move(field), range,
      [range](const IniSection& s, const std::string& k) { return s.GetInt(k, range); },
      [member](Options& o, int64_t x) { o.*member = static_cast<Int>(x); });
}

// An angle: degrees in `deg_range` under a "*_deg" key, radians in the
// member (named "*_rad" in messages).
template <class Options>
OptionField<Options> Angle(std::string key, double Options::*member, Range deg_range) {
  std::string field = internal::RadiansFieldName(key);
  return internal::RangedField<Options>(
      std::move(key), [member](const Options& o) { return o.*member; }, std::move(field),
      deg_range.Converted(internal::AngleDegToRad),
      [deg_range](const IniSection& s, const std::string& k) { return s.GetAngleDeg(k, deg_range); },
      [member](Options& o, double x) { o.*member = x; });
}

// A number in another unit than the code's: the file holds x in
// `ini_range`, the member holds x * scale (scale > 0) and is reported as
// `field`.
template <class Options>
OptionField<Options> Scaled(std::string key, std::string field, double Options::*member,
                            Range ini_range, double scale) {
  if (!(scale > 0)) throw std::logic_error(key + ": Scaled() needs a scale > 0");
  return internal::RangedField<Options>(
      std::move(key), [member](const Options& o) { return o.*member; }, std::move(field),
      ini_range.Converted([scale](double x) { return x * scale; }),
      [ini_range](const IniSection& s, const std::string& k) { return s.GetDouble(k, ini_range); },
      [member, scale](Options& o, double x) { o.*member = x * scale; });
}

// true/false, yes/no, on/off, 1/0; nothing to check.
template <class Options>
OptionField<Options> Flag(std::string key, bool Options::*member) {
  auto read = [key, member](const IniSection& s, Options& o, KeyUse use) {
    if (use == KeyUse::kRequired || s.Has(key)) o.*member = s.GetBool(key);
  };
  return {std::move(key), std::move(read), {}};
}

// Free text as written (possibly empty); nothing to check.
template <class Options>
OptionField<Options> Text(std::string key, std::string Options::*member) {
  auto read = [key, member](const IniSection& s, Options& o, KeyUse use) {
    if (use == KeyUse::kRequired || s.Has(key)) o.*member = s.GetString(key);
  };
  return {std::move(key), std::move(read), {}};
}

// A list of numbers, each in `each` (IniSection::GetDoubleList).
template <class Options>
OptionField<Options> Numbers(std::string key, std::vector<double> Options::*member, Range each) {
  std::function<void(const Options&, Validator&)> check = [key, member, each](const Options& o,
                                                                              Validator& v) {
    bool ok = true;
    for (double x : o.*member) ok = ok && each.Contains(x);
    v.Check(ok, key, o.*member, "each element must be " + each.Describe());
  };
  auto read = [key, member, each, check](const IniSection& s, Options& o, KeyUse use) {
    internal::ReadKey(
        s, o, use, key, check,
        [each](const IniSection& sec, const std::string& k) { return sec.GetDoubleList(k, each); },
        [member](Options& opt, std::vector<double> x) { opt.*member = std::move(x); });
  };
  return {std::move(key), std::move(read), std::move(check)};
}

// One of N names, each standing for a value of the member (an enum, an int,
// a string): Choice("loss", &O::loss, {{"none", Loss::kNone}, {"huber", Loss::kHuber}}).
// Reading accepts exactly the names (IniSection::GetChoice); checking
// requires one of the values: "loss = 7: must be none or huber".
template <class Options, class Value, size_t N>
OptionField<Options> Choice(std::string key, Value Options::*member,
                            const std::pair<std::string_view, Value> (&choices)[N]) {
  std::array<std::pair<std::string_view, Value>, N> list;
  std::vector<std::string_view> names;
  for (size_t i = 0; i < N; ++i) {
    list[i] = choices[i];
    names.push_back(choices[i].first);
  }
  std::function<void(const Options&, Validator&)> check =
      [key, member, list, rule = "must be " + internal::DescribeNames(names)](const Options& o,
                                                                             Validator& v) {
        bool known = false;
        for (const auto& [name, value] : list) known = known || o.*member == value;
        if constexpr (std::is_enum_v<Value>) {
          v.Check(known, key, static_cast<std::underlying_type_t<Value>>(o.*member), rule);
        } else {
          v.Check(known, key, o.*member, rule);
        }
      };
  auto read = [key, member, list](const IniSection& s, Options& o, KeyUse use) {
    // GetChoice takes an initializer_list: expand the N names into one.
    const auto get = [&]<size_t... I>(std::index_sequence<I...>, const std::string_view* def) {
      return def ? s.GetChoice(key, {list[I].first...}, *def) : s.GetChoice(key, {list[I].first...});
    };
    const std::string_view* def = nullptr;
    if (use == KeyUse::kOptional) {
      for (const auto& [name, value] : list) {
        if (!def && o.*member == value) def = &name;
      }
      if (!def) internal::ThrowBadDefault(s.Where(key), "value is not one of the choices");
    }
    const std::string name = get(std::make_index_sequence<N>{}, def);
    for (const auto& [n, value] : list) {
      if (n == name) o.*member = value;
    }
  };
  return {std::move(key), std::move(read), std::move(check)};
}

// Anything else: `read(section, options)` reads the key(s) as it must
// (required or with defaults, whatever the entry's contract is) and
// `check(options, validator)` checks the result (optional).
template <class Options>
OptionField<Options> Custom(std::string keys,
                            std::function<void(const IniSection&, Options&)> read,
                            std::function<void(const Options&, Validator&)> check = {}) {
  return {std::move(keys),
          [read = std::move(read)](const IniSection& s, Options& o, KeyUse) { read(s, o); },
          std::move(check)};
}

}  // namespace evermap::config
