// Strict INI reading for every evermap configuration file.
//
// MRPT's config classes are forgiving: unknown keys are ignored, "12xyz"
// reads as 12, duplicates silently overwrite each other. evermap wants a typo
// in a config file to stop the run with a message that says exactly what is
// wrong, so this reader wraps mrpt::config::CConfigFileMemory (MRPT stays out
// of this header) and adds:
//  - a structural scan: malformed lines, duplicate sections and duplicate
//    keys are errors when the file is loaded;
//  - typed getters that parse the whole value and check a Range;
//  - consumption tracking: every getter marks its key as read, and
//    IniFile::ExpectAllConsumed() reports every section and key nobody read.
// Every error is an evermap::ConfigError naming the file, [section], key,
// the offending value and what was expected, e.g.
//   ini/map.ini [node_placement] spacing_m = "12xyz": expected a number in (0, 100]
//
// File format (as parsed by MRPT 2.5.8, plus the checks above):
//  - "[section]" headers, "key = value" lines; surrounding whitespace is
//    ignored. Section and key names are case-sensitive here (MRPT itself
//    compares them case-insensitively, so "[A]" after "[a]", or "K" and "k"
//    in one section, are reported as duplicates).
//  - Full-line comments start with ';', '#' or "//". An inline comment
//    starts at ';', '#' or "//" at the start of the value or preceded by
//    whitespace: "k = 5 ; why" and "k = 5 // why" are both 5, while
//    "url = http://x" and "tag = a#b" are kept whole. Values are never
//    unquoted: k = "5" is the text "5" with its quotes, not a number.
//  - A line ending in '\' continues on the next line (MRPT).
//  - MRPT's preprocessor runs first: "@define NAME value", "${NAME}",
//    "$env{VAR}" and "$eval{expr}" are expanded (an unknown ${NAME} is an
//    error). MRPT 2.5.8 has no "@include": its parser would silently drop
//    the line, so it is reported as an error instead.
//  - Keys before the first [section] belong to the section named "".
//
// Not thread-safe: reading marks keys consumed in state shared by the
// IniFile and all its IniSection handles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "evermap/core/options.h"  // Range

namespace evermap::config {

namespace internal {
struct IniData;  // parsed contents plus consumption state; see ini.cpp
}  // namespace internal

class IniSection;

// A parsed INI file. Copies share the same contents and consumption state.
class IniFile {
 public:
  // Reads and parses `path`. ConfigError naming the path if the file cannot
  // be read or does not parse (see the file format above).
  static IniFile Load(const std::string& path);
  // Parses `text`; `source_name` stands in for the file name in messages.
  static IniFile FromString(const std::string& text, const std::string& source_name);

  // The file path or source name; every message starts with it.
  const std::string& source() const;
  // Section names in file order ("" first if there are top-level keys).
  std::vector<std::string> SectionNames() const;
  // Does not mark the section as read.
  bool HasSection(const std::string& name) const;
  // Marks the section as read; ConfigError if the file does not have it.
  IniSection Section(const std::string& name) const;
  // Marks the section as read if present.
  std::optional<IniSection> OptionalSection(const std::string& name) const;

  // Throws a ConfigError with one line per section never obtained through
  // Section()/OptionalSection() and per key never read through a getter,
  // with a "did you mean" hint when a name the program asked for is close.
  // Call it after every component has read its options.
  void ExpectAllConsumed() const;

 private:
  explicit IniFile(std::shared_ptr<internal::IniData> data) : data_(std::move(data)) {}
  std::shared_ptr<internal::IniData> data_;
};

// A cheap handle to one section of an IniFile; copying is fine.
//
// Getters without a default throw ConfigError if the key is missing; the
// overloads with a default return it when the key is absent. A key that is
// present is always parsed and range-checked, so "k =" (empty) is an error
// even when a default exists. A default that violates its own Range is a
// programming error (std::logic_error). Every getter marks the key as read.
class IniSection {
 public:
  const std::string& name() const;
  // "file.ini [section]" and "file.ini [section] key" for messages.
  std::string Where() const;
  std::string Where(const std::string& key) const;
  // Key names in file order. Neither marks anything as read.
  std::vector<std::string> Keys() const;
  bool Has(const std::string& key) const;

  // The value as written (after comment removal and trimming); may be empty.
  std::string GetString(const std::string& key) const;
  std::string GetString(const std::string& key, const std::string& def) const {
    return Has(key) ? GetString(key) : def;
  }

  // The value, which must be exactly one of `allowed` (case-sensitive).
  std::string GetChoice(const std::string& key,
                        std::initializer_list<std::string_view> allowed) const;
  std::string GetChoice(const std::string& key, std::initializer_list<std::string_view> allowed,
                        std::string_view def) const;

  // A finite decimal number, e.g. "-1.5", "+2", "3e-4". Rejected: empty,
  // trailing or leading garbage ("12xyz"), nan, inf, hex and overflow.
  double GetDouble(const std::string& key, Range r = Range::Any()) const;
  double GetDouble(const std::string& key, double def, Range r = Range::Any()) const {
    CheckDefault(key, def, r);
    return Has(key) ? GetDouble(key, r) : def;
  }

  // A decimal integer literal that fits in int64 ("3.5", "1e3", "0x10" are
  // errors).
  int64_t GetInt(const std::string& key, Range r = Range::Any()) const;
  int64_t GetInt(const std::string& key, int64_t def, Range r = Range::Any()) const {
    CheckDefault(key, static_cast<double>(def), r);
    return Has(key) ? GetInt(key, r) : def;
  }

  // true/false, yes/no, on/off, 1/0, case-insensitive.
  bool GetBool(const std::string& key) const;
  bool GetBool(const std::string& key, bool def) const { return Has(key) ? GetBool(key) : def; }

  // An angle written in degrees, returned in RADIANS. `deg_range` and
  // `def_deg` are in degrees. The key must end in "_deg" so that the unit is
  // visible in the file (std::logic_error otherwise).
  double GetAngleDeg(const std::string& key, Range deg_range = Range::Any()) const;
  double GetAngleDeg(const std::string& key, double def_deg, Range deg_range = Range::Any()) const;

  // Numbers separated by commas and/or whitespace ("1, 2 3"); each one is
  // parsed like GetDouble and checked against `each`. An empty value is an
  // empty list; empty elements ("1,,2", "1,") are errors.
  std::vector<double> GetDoubleList(const std::string& key, Range each = Range::Any()) const;
  std::vector<double> GetDoubleList(const std::string& key, const std::vector<double>& def,
                                    Range each = Range::Any()) const;

 private:
  friend class IniFile;
  IniSection(std::shared_ptr<internal::IniData> data, size_t index)
      : data_(std::move(data)), index_(index) {}
  // Marks `key` as asked for and, if present, as read; nullptr if absent.
  const std::string* Lookup(const std::string& key) const;
  // Lookup() or a ConfigError "missing required key ... (<expected>)".
  const std::string& Require(const std::string& key, const std::string& expected) const;
  // Require() parsed with ParseDouble and checked against `r`.
  double ReadDouble(const std::string& key, const Range& r, std::string_view noun) const;
  // std::logic_error unless `def` is in `r`: a default must obey its own rule.
  void CheckDefault(const std::string& key, double def, const Range& r) const;

  std::shared_ptr<internal::IniData> data_;
  size_t index_;
};

}  // namespace evermap::config
