#include "evermap/core/ini.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/config/config_parser.h>

#include <algorithm>
#include <cctype>
#include <numbers>
#include <set>
#include <stdexcept>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/core/text_lines.h"

namespace evermap::config {

namespace internal {
struct Entry {
  std::string key, value;
  bool consumed = false;
};
struct SectionData {
  std::string name;
  std::vector<Entry> entries;
  bool consumed = false;
  std::set<std::string> asked;  // every key the program looked up, for "did you mean"
};
struct IniData {
  std::string source;
  std::vector<SectionData> sections;
  std::set<std::string> asked_sections;
};
}  // namespace internal

namespace {

using internal::Entry;
using internal::SectionData;

// Exactly the characters MRPT's INI parser (SimpleIni) trims: with a wider
// set ('\v', '\f'), Scan() and MRPT would disagree on key names.
constexpr std::string_view kBlank = " \t\r\n";

std::string_view Trim(std::string_view s) {
  const size_t first = s.find_first_not_of(kBlank);
  return first == s.npos ? std::string_view()
                         : s.substr(first, s.find_last_not_of(kBlank) - first + 1);
}

// MRPT compares section and key names case-insensitively.
bool SameNoCase(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  });
}

bool StartsComment(std::string_view s) {
  return s.starts_with(';') || s.starts_with('#') || s.starts_with("//");
}

// MRPT already cut " // ..." off values; ';' and '#' comments are cut the
// same way (at the start or after whitespace) so the three styles agree.
std::string CleanValue(std::string_view v) {
  for (size_t i = 0; i < v.size(); ++i) {
    const bool after_blank = i == 0 || kBlank.find(v[i - 1]) != kBlank.npos;
    if (after_blank && StartsComment(v.substr(i))) v = v.substr(0, i);
  }
  return std::string(Trim(v));
}

// Section and key names come from the file: echoed cut (text.h ShownText).
std::string SectionWhere(const std::string& source, const std::string& section) {
  return section.empty() ? source : source + " [" + ShownText(section) + "]";
}

TextSource IniTextSource() {
  return {"an INI file", "\"key = value\", \"[section]\" or a comment", "an INI configuration file"};
}

std::string JoinProblems(const std::vector<std::string>& problems) {
  constexpr size_t kMaxListed = 50;  // a wrong file must not flood the terminal
  std::string msg = problems.front();
  for (size_t i = 1; i < std::min(problems.size(), kMaxListed); ++i) msg += "\n" + problems[i];
  const size_t more = problems.size() - std::min(problems.size(), kMaxListed);
  return more ? msg + "\n... and " + std::to_string(more) + " more" : msg;
}

// MRPT exceptions carry a banner and a backtrace; keep the message line.
std::string CleanMrptMessage(const std::string& what) {
  const size_t pos = what.find("Message:");
  if (pos == std::string::npos) return std::string(Trim(what));
  return std::string(Trim(std::string_view(what).substr(pos + 8, what.find('\n', pos) - pos - 8)));
}

// Records `key` as asked for (for "did you mean") and finds it.
Entry* FindEntry(SectionData& sec, const std::string& key) {
  sec.asked.insert(key);
  const auto it = std::find_if(sec.entries.begin(), sec.entries.end(),
                               [&](const Entry& e) { return e.key == key; });
  return it == sec.entries.end() ? nullptr : &*it;
}

// ConfigError "<where> = "<value>": expected <expected> (<why>)" if a
// parser reported `why` or the parsed value is out of range.
void ExpectValid(const std::string& where, std::string_view value, const std::string& expected,
                 const std::optional<std::string>& why, bool in_range = true) {
  if (why || !in_range) {
    throw ConfigError(where + " = " + QuoteValue(value) + ": expected " + expected +
                      (why && !why->empty() ? " (" + *why + ")" : ""));
  }
}

// Our own pass over the preprocessed text. MRPT's parser silently drops
// malformed lines and merges duplicate sections and keys, so the structure
// is checked here (first problem wins); MRPT only supplies the values.
std::vector<SectionData> Scan(const std::string& source, std::string_view text) {
  std::vector<SectionData> sections;
  const auto where = [&] {
    return sections.empty() ? source : SectionWhere(source, sections.back().name);
  };
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
  while (!text.empty()) {
    const size_t eol = text.find_first_of("\r\n");  // SimpleIni ends lines at either
    const std::string_view line = Trim(text.substr(0, eol));
    text.remove_prefix(eol == text.npos ? text.size() : eol + 1);
    if (line.empty() || StartsComment(line)) continue;
    if (line[0] == '[') {
      const size_t close = line.find(']');
      const std::string_view name = Trim(line.substr(1, close - 1));
      const std::string_view after = close == line.npos ? "?" : Trim(line.substr(close + 1));
      if (name.empty() || name.find('[') != name.npos || !(after.empty() || StartsComment(after))) {
        throw ConfigError(source + ": malformed section header " + QuoteValue(line));
      }
      for (const SectionData& s : sections) {
        if (SameNoCase(s.name, name)) {
          throw ConfigError(source + ": duplicate section [" + ShownText(name) + "] (already [" +
                            ShownText(s.name) + "]; MRPT would silently merge them)");
        }
      }
      sections.push_back({std::string(name), {}, false, {}});
      continue;
    }
    if (line.starts_with("@include")) {
      throw ConfigError(where() + ": " + QuoteValue(line) +
                        ": @include is not supported by MRPT 2.5.8 (it would silently skip it)");
    }
    const std::string_view key = Trim(line.substr(0, line.find('=')));
    if (key.size() == line.size() || key.empty() || line[0] == '@') {
      throw ConfigError(where() + ": malformed line " + QuoteValue(line) +
                        " (expected \"key = value\", \"[section]\" or a comment)");
    }
    if (sections.empty()) sections.push_back({"", {}, false, {}});  // keys before any header
    for (const Entry& e : sections.back().entries) {
      if (SameNoCase(e.key, key)) {
        throw ConfigError(where() + " " + ShownText(key) + ": duplicate key (already set as \"" +
                          ShownText(e.key) + "\"; MRPT would silently keep the last value)");
      }
    }
    sections.back().entries.push_back({std::string(key), "", false});
  }
  return sections;
}

}  // namespace

// ---------------------------------------------------------------- IniFile

IniFile IniFile::Load(const std::string& path) {
  // CConfigFile would treat a missing file as an empty one, so read the text
  // here (bounded, core/text_lines.h) and parse it from memory.
  std::string text;
  try {
    text = ReadBoundedText(path, kIniTextLimits, IniTextSource());
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    throw ConfigError(e.what());  // a config file that cannot be read is a configuration error
  }
  return FromString(text, path);
}

IniFile IniFile::FromString(const std::string& text, const std::string& source_name) {
  // MRPT works on C strings; a NUL would silently end the file there.
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    throw ConfigError(source_name + ": NUL byte at offset " + std::to_string(nul) +
                      " (not a text file?)");
  }
  // The same budget as a file (Load): a 10 MB line is not a configuration.
  try {
    ForEachTextLine(text, source_name, kIniTextLimits, IniTextSource(), [](std::string_view, size_t) {});
  } catch (const Error& e) {
    throw ConfigError(e.what());
  }
  auto data = std::make_shared<internal::IniData>();
  data->source = source_name;
  mrpt::config::CConfigFileMemory mrpt_ini;
  try {
    // setContent() runs config_parser() (@define, ${}, $env{}, $eval{} and
    // '\' continuations) itself; running it here as well lets Scan() see
    // exactly the text MRPT's INI parser sees.
    data->sections = Scan(source_name, mrpt::config::config_parser(text));
    mrpt_ini.setContent(text);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(source_name + ": " + CleanMrptMessage(e.what()));
  }
  const std::string absent = "\x01(absent)\x01";
  for (SectionData& sec : data->sections) {
    for (Entry& e : sec.entries) {
      e.value = mrpt_ini.read_string(sec.name, e.key, absent);
      if (e.value == absent) {  // Scan() and MRPT disagree: a bug in Scan()
        throw std::logic_error(SectionWhere(source_name, sec.name) + " " + QuoteValue(e.key) +
                               ": key not found by MRPT's parser");
      }
      e.value = CleanValue(e.value);
    }
  }
  return IniFile(std::move(data));
}

const std::string& IniFile::source() const { return data_->source; }

std::vector<std::string> IniFile::SectionNames() const {
  std::vector<std::string> names;
  for (const SectionData& s : data_->sections) names.push_back(s.name);
  return names;
}

bool IniFile::HasSection(const std::string& name) const {
  const auto names = SectionNames();
  data_->asked_sections.insert(name);
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::optional<IniSection> IniFile::OptionalSection(const std::string& name) const {
  if (!HasSection(name)) return std::nullopt;
  const auto names = SectionNames();
  const size_t i = std::find(names.begin(), names.end(), name) - names.begin();
  data_->sections[i].consumed = true;
  return IniSection(data_, i);
}

IniSection IniFile::Section(const std::string& name) const {
  if (auto s = OptionalSection(name)) return *s;
  std::string msg = data_->source + ": missing required section [" + name + "]";
  if (auto near = SuggestName(name, SectionNames())) msg += " (the file has [" + *near + "])";
  throw ConfigError(msg);
}

void IniFile::ExpectAllConsumed() const {
  const std::vector<std::string> asked(data_->asked_sections.begin(), data_->asked_sections.end());
  std::vector<std::string> problems;
  for (const SectionData& sec : data_->sections) {
    if (!sec.consumed && !sec.name.empty()) {
      std::string p = data_->source + ": unknown section [" + ShownText(sec.name) + "]";
      if (auto near = SuggestName(sec.name, asked)) p += " (did you mean [" + *near + "]?)";
      problems.push_back(p);
      continue;
    }
    const std::vector<std::string> asked_keys(sec.asked.begin(), sec.asked.end());
    for (const Entry& e : sec.entries) {
      if (e.consumed) continue;
      std::string p = SectionWhere(data_->source, sec.name) + " " + ShownText(e.key) + " = " +
                      QuoteValue(e.value) + ": " +
                      (sec.consumed ? "unknown key" : "key outside any [section]");
      if (auto near = SuggestName(e.key, asked_keys)) p += " (did you mean \"" + *near + "\"?)";
      problems.push_back(p);
    }
  }
  if (!problems.empty()) throw ConfigError(JoinProblems(problems));
}

// ---------------------------------------------------------------- IniSection

const std::string& IniSection::name() const { return data_->sections[index_].name; }
std::string IniSection::Where() const { return SectionWhere(data_->source, name()); }
std::string IniSection::Where(const std::string& key) const { return Where() + " " + ShownText(key); }

std::vector<std::string> IniSection::Keys() const {
  std::vector<std::string> keys;
  for (const Entry& e : data_->sections[index_].entries) keys.push_back(e.key);
  return keys;
}

bool IniSection::Has(const std::string& key) const {
  return FindEntry(data_->sections[index_], key) != nullptr;
}

const std::string* IniSection::Lookup(const std::string& key) const {
  Entry* e = FindEntry(data_->sections[index_], key);
  if (e) e->consumed = true;
  return e ? &e->value : nullptr;
}

void IniSection::CheckDefault(const std::string& key, double def, const Range& r) const {
  if (!r.Contains(def)) {
    throw std::logic_error(Where(key) + ": default " + FormatNumber(def) + " is not " +
                           r.Describe());
  }
}

const std::string& IniSection::Require(const std::string& key, const std::string& expected) const {
  if (const std::string* v = Lookup(key)) return *v;
  std::string msg = Where() + ": missing required key \"" + key + "\" (" + expected + ")";
  if (auto near = SuggestName(key, Keys())) msg += "; the section has \"" + *near + "\"";
  throw ConfigError(msg);
}

std::string IniSection::GetString(const std::string& key) const { return Require(key, "a string"); }

namespace {
std::string DescribeChoices(std::initializer_list<std::string_view> allowed) {
  std::string out = "one of ";
  for (std::string_view a : allowed) out += (out.size() > 7 ? ", " : "") + QuoteValue(a);
  return out;
}
}  // namespace

std::string IniSection::GetChoice(const std::string& key,
                                  std::initializer_list<std::string_view> allowed) const {
  const std::string& v = Require(key, DescribeChoices(allowed));
  const bool known = std::find(allowed.begin(), allowed.end(), v) != allowed.end();
  ExpectValid(Where(key), v, DescribeChoices(allowed), std::nullopt, known);
  return v;
}

std::string IniSection::GetChoice(const std::string& key,
                                  std::initializer_list<std::string_view> allowed,
                                  std::string_view def) const {
  if (std::find(allowed.begin(), allowed.end(), def) == allowed.end()) {
    throw std::logic_error(Where(key) + ": default " + QuoteValue(def) + " is not " +
                           DescribeChoices(allowed));
  }
  return Has(key) ? GetChoice(key, allowed) : std::string(def);
}

double IniSection::ReadDouble(const std::string& key, const Range& r, std::string_view noun) const {
  const std::string& v = Require(key, r.Describe(noun));
  double x = 0;
  const auto why = ParseDouble(v, x);
  ExpectValid(Where(key), v, r.Describe(noun), why, r.Contains(x));
  return x;
}

double IniSection::GetDouble(const std::string& key, Range r) const {
  return ReadDouble(key, r, "a number");
}

int64_t IniSection::GetInt(const std::string& key, Range r) const {
  const std::string& v = Require(key, r.Describe("an integer"));
  int64_t x = 0;
  const auto why = ParseInt(v, x);
  ExpectValid(Where(key), v, r.Describe("an integer"), why, r.Contains(static_cast<double>(x)));
  return x;
}

bool IniSection::GetBool(const std::string& key) const {
  static const std::string kExpected = "a boolean (true/false, yes/no, on/off, 1/0)";
  const std::string& v = Require(key, kExpected);
  bool b = false;
  ExpectValid(Where(key), v, kExpected, ParseBool(v, b));
  return b;
}

namespace {
// Dividing first keeps the common angles exact: 90 -> pi/2, 45 -> pi/4.
double DegToRad(double deg) { return deg / 180.0 * std::numbers::pi; }
void RequireDegSuffix(const std::string& where, const std::string& key) {
  if (!key.ends_with("_deg")) throw std::logic_error(where + ": GetAngleDeg() needs a *_deg key");
}
}  // namespace

double IniSection::GetAngleDeg(const std::string& key, Range deg_range) const {
  RequireDegSuffix(Where(key), key);
  return DegToRad(ReadDouble(key, deg_range, "an angle (degrees)"));
}

double IniSection::GetAngleDeg(const std::string& key, double def_deg, Range deg_range) const {
  RequireDegSuffix(Where(key), key);
  CheckDefault(key, def_deg, deg_range);
  return Has(key) ? GetAngleDeg(key, deg_range) : DegToRad(def_deg);
}

std::vector<double> IniSection::GetDoubleList(const std::string& key, Range each) const {
  const std::string expected = each.Describe("a list of numbers");
  const std::string& v = Require(key, expected);
  std::vector<double> out;
  ExpectValid(Where(key), v, expected, ParseDoubleList(v, each, out));
  return out;
}

std::vector<double> IniSection::GetDoubleList(const std::string& key,
                                              const std::vector<double>& def, Range each) const {
  for (double d : def) CheckDefault(key, d, each);
  return Has(key) ? GetDoubleList(key, each) : def;
}

}  // namespace evermap::config
