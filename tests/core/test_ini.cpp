#include "evermap/core/ini.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "evermap/core/error.h"
#include "error_messages.h"

namespace evermap::config {
namespace {

// EXPECT_HAS(text, part): `text` contains `part`; prints both otherwise.
::testing::AssertionResult HasPart(const char*, const char*, const std::string& text,
                                   const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "message:  " << text << "\nlacks:    " << part;
}
#define EXPECT_HAS(text, part) EXPECT_PRED_FORMAT2(HasPart, text, part)

constexpr double kPi = std::numbers::pi;

IniFile Parse(const std::string& text) { return IniFile::FromString(text, "ini/map.ini"); }

using evermap::testing::ConfigErrorOf;

// The message of reading `key` from [s] of "[s]\nkey = <value>".
template <class Read>
std::string ValueError(const std::string& value, Read read) {
  const IniFile ini = Parse("[s]\nk = " + value + "\n");
  return ConfigErrorOf([&] { read(ini.Section("s"), "k"); });
}

// --------------------------------------------------------------- happy paths

TEST(Ini, ReadsEveryTypeAndAcceptsWhatWasRead) {
  const IniFile ini = Parse(
      "# comment\n"
      "[node_placement]\n"
      "name = corridor A\n"
      "mode = grid\n"
      "  spacing_m   =   2.5   \n"
      "count = -42\n"
      "plus = +7\n"
      "enabled = Yes\n"
      "heading_deg = 90\n"
      "offsets = 1, 2 3,4\n"
      "[empty]\n");
  const IniSection s = ini.Section("node_placement");
  EXPECT_EQ(s.name(), "node_placement");
  EXPECT_EQ(s.GetString("name"), "corridor A");
  EXPECT_EQ(s.GetChoice("mode", {"grid", "free"}), "grid");
  EXPECT_EQ(s.GetDouble("spacing_m", Range::OpenClosed(0, 100)), 2.5);
  EXPECT_EQ(s.GetInt("count"), -42);
  EXPECT_EQ(s.GetInt("plus", Range::Positive()), 7);
  EXPECT_TRUE(s.GetBool("enabled"));
  EXPECT_EQ(s.GetAngleDeg("heading_deg"), kPi / 2);
  EXPECT_EQ(s.GetDoubleList("offsets"), (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(ini.SectionNames(), (std::vector<std::string>{"node_placement", "empty"}));
  EXPECT_TRUE(ini.OptionalSection("empty").has_value());
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
}

TEST(Ini, DefaultsApplyOnlyToAbsentKeys) {
  const IniSection s = Parse("[s]\npresent = 3\n").Section("s");
  EXPECT_EQ(s.GetDouble("present", 1.0), 3.0);
  EXPECT_EQ(s.GetDouble("absent", 1.5, Range::Positive()), 1.5);
  EXPECT_EQ(s.GetInt("absent", 9), 9);
  EXPECT_FALSE(s.GetBool("absent", false));
  EXPECT_EQ(s.GetString("absent", "x"), "x");
  EXPECT_EQ(s.GetChoice("absent", {"a", "b"}, "b"), "b");
  EXPECT_EQ(s.GetAngleDeg("absent_deg", 180.0), kPi);
  EXPECT_EQ(s.GetDoubleList("absent", {1.0, 2.0}), (std::vector<double>{1.0, 2.0}));
}

TEST(Ini, PresentValueIsCheckedEvenWithADefault) {
  const IniSection s = Parse("[s]\nk = 500\ne =\n").Section("s");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetDouble("k", 1.0, Range::Closed(0, 100)); }),
             "k = \"500\": expected a number in [0, 100]");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetInt("e", 1); }), "the value is empty");
}

TEST(Ini, ProgrammingErrorsAreLogicErrors) {
  const IniSection s = Parse("[s]\n").Section("s");
  EXPECT_THROW(s.GetDouble("k", -1.0, Range::Positive()), std::logic_error);
  EXPECT_THROW(s.GetInt("k", 0, Range::Positive()), std::logic_error);
  EXPECT_THROW(s.GetChoice("k", {"a", "b"}, "c"), std::logic_error);
  EXPECT_THROW(s.GetDoubleList("k", {1.0, -1.0}, Range::NonNegative()), std::logic_error);
  EXPECT_THROW(s.GetAngleDeg("k_deg", 270.0, Range::Closed(-180, 180)), std::logic_error);
  EXPECT_THROW(s.GetAngleDeg("yaw"), std::logic_error);  // the key must say "_deg"
  EXPECT_THROW(s.GetAngleDeg("yaw", 0.0), std::logic_error);
}

TEST(Ini, DegreesBecomeRadians) {
  const IniSection s =
      Parse("[s]\nyaw_deg = 180\npitch_deg = -45\nroll_deg = 30\nzero_deg = 0\n").Section("s");
  EXPECT_EQ(s.GetAngleDeg("yaw_deg"), kPi);
  EXPECT_EQ(s.GetAngleDeg("pitch_deg"), -kPi / 4);
  EXPECT_DOUBLE_EQ(s.GetAngleDeg("roll_deg"), kPi / 6);
  EXPECT_EQ(s.GetAngleDeg("zero_deg"), 0.0);
  // The range is in degrees, as the user wrote them.
  EXPECT_HAS(ConfigErrorOf([&] { s.GetAngleDeg("yaw_deg", Range::Open(-180, 180)); }),
             "yaw_deg = \"180\": expected an angle (degrees) in (-180, 180)");
}

TEST(Ini, ListSeparatorsAndEmptyList) {
  const IniSection s = Parse("[s]\na = 1,2,3\nb = 1 2\t3\nc = -1.5 , +2e1\nd =\n").Section("s");
  EXPECT_EQ(s.GetDoubleList("a"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(s.GetDoubleList("b"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(s.GetDoubleList("c"), (std::vector<double>{-1.5, 20}));
  EXPECT_TRUE(s.GetDoubleList("d").empty());
}

TEST(Ini, BooleanSpellings) {
  for (const auto& [text, value] : std::vector<std::pair<std::string, bool>>{{"true", true},
                                                                             {"FALSE", false},
                                                                             {"on", true},
                                                                             {"Off", false},
                                                                             {"1", true},
                                                                             {"0", false},
                                                                             {"yes", true},
                                                                             {"NO", false}}) {
    EXPECT_EQ(Parse("[s]\nk = " + text + "\n").Section("s").GetBool("k"), value) << text;
  }
}

TEST(Ini, CommentsInAllThreeStyles) {
  const IniSection s = Parse(
                           "; full-line comment\n"
                           "// full-line comment\n"
                           "[s]  ; header comment\n"
                           "a = 5 ; why\n"
                           "b = 6 # why\n"
                           "c = 7 // why\n"
                           "d = 8\t;tab before\n"
                           "url = http://example.com/x\n"
                           "tag = a#b;c\n"
                           "blank = ; only a comment\n")
                           .Section("s");
  EXPECT_EQ(s.GetInt("a"), 5);
  EXPECT_EQ(s.GetInt("b"), 6);
  EXPECT_EQ(s.GetInt("c"), 7);
  EXPECT_EQ(s.GetInt("d"), 8);
  EXPECT_EQ(s.GetString("url"), "http://example.com/x");
  EXPECT_EQ(s.GetString("tag"), "a#b;c");
  EXPECT_EQ(s.GetString("blank"), "");
}

TEST(Ini, ValuesAreNotUnquoted) {
  const IniSection s = Parse("[s]\nk = \"5\"\n").Section("s");
  EXPECT_EQ(s.GetString("k"), "\"5\"");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetDouble("k"); }), "expected a number");
}

TEST(Ini, MrptPreprocessorStillWorks) {
  const IniSection s = Parse(
                           "@define SPACING 2.5\n"
                           "[s]\n"
                           "spacing_m = ${SPACING}\n"
                           "twice_m = $eval{2*SPACING}\n"
                           "long = 1, 2, \\\n  3\n")
                           .Section("s");
  EXPECT_EQ(s.GetDouble("spacing_m"), 2.5);
  EXPECT_EQ(s.GetDouble("twice_m"), 5.0);
  EXPECT_EQ(s.GetDoubleList("long"), (std::vector<double>{1, 2, 3}));
  const std::string msg = ConfigErrorOf([] { Parse("[s]\nk = ${NOPE}\n"); });
  EXPECT_HAS(msg, "ini/map.ini: ");
  EXPECT_HAS(msg, "Unknown variable `${NOPE}`");
}

TEST(Ini, KeysBeforeAnySectionBelongToSectionEmpty) {
  const IniFile ini = Parse("version = 3\n[s]\n");
  EXPECT_EQ(ini.Section("").GetInt("version"), 3);
  EXPECT_EQ(ini.Section("").Where("version"), "ini/map.ini version");
  EXPECT_HAS(ConfigErrorOf([] { Parse("stray = 1\n[s]\n").ExpectAllConsumed(); }),
             "ini/map.ini stray = \"1\": key outside any [section]");
}

TEST(Ini, HandlesShareConsumptionAndQueriesDoNotConsume) {
  const IniFile ini = Parse("[s]\na = 1\nb = 2\n");
  EXPECT_TRUE(ini.HasSection("s"));
  const IniSection s = ini.Section("s");
  const IniSection copy = s;  // NOLINT(performance-unnecessary-copy-initialization)
  EXPECT_TRUE(s.Has("a"));
  EXPECT_EQ(s.Keys(), (std::vector<std::string>{"a", "b"}));
  copy.GetInt("a");
  const std::string msg = ConfigErrorOf([&] { ini.ExpectAllConsumed(); });
  EXPECT_HAS(msg, "ini/map.ini [s] b = \"2\": unknown key");
  EXPECT_EQ(msg.find(" a "), std::string::npos);
}

TEST(Ini, CrLfLineEndingsAndByteOrderMark) {
  const IniSection s = Parse("\xEF\xBB\xBF[s]\r\nk = 4\r\n").Section("s");
  EXPECT_EQ(s.GetInt("k"), 4);
  // MRPT (SimpleIni) also ends a line at a lone CR; so must the strict scan.
  EXPECT_EQ(Parse("[s]\rk = 5\r").Section("s").GetInt("k"), 5);
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\nk = 5\r6\n"); }), "malformed line \"6\"");
}

// ------------------------------------------------------------ unread entries

TEST(Ini, UnknownSectionIsReportedWithASuggestion) {
  const IniFile ini = Parse("[nodeplacement]\nspacing_m = 1\n");
  EXPECT_FALSE(ini.OptionalSection("node_placement").has_value());
  EXPECT_EQ(ConfigErrorOf([&] { ini.ExpectAllConsumed(); }),
            "ini/map.ini: unknown section [nodeplacement] (did you mean [node_placement]?)");
}

TEST(Ini, UnknownKeyIsReportedWithValueAndSuggestion) {
  const IniFile ini = Parse("[node_placement]\nspacng_m = 5\nbogus = x\n");
  EXPECT_EQ(ini.Section("node_placement").GetDouble("spacing_m", 1.0), 1.0);
  // One line per problem, in file order.
  EXPECT_EQ(ConfigErrorOf([&] { ini.ExpectAllConsumed(); }),
            "ini/map.ini [node_placement] spacng_m = \"5\": unknown key (did you mean "
            "\"spacing_m\"?)\n"
            "ini/map.ini [node_placement] bogus = \"x\": unknown key");
}

// ------------------------------------------------------------ missing things

TEST(Ini, MissingRequiredKeyNamesWhatWasExpected) {
  const IniSection s = Parse("[node_placement]\nspacng_m = 5\n").Section("node_placement");
  EXPECT_EQ(ConfigErrorOf([&] { s.GetDouble("spacing_m", Range::OpenClosed(0, 100)); }),
            "ini/map.ini [node_placement]: missing required key \"spacing_m\" "
            "(a number in (0, 100]); the section has \"spacng_m\"");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetString("name"); }),
             "missing required key \"name\" (a string)");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetInt("n", Range::AtLeast(1)); }), "(an integer >= 1)");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetBool("b"); }), "(a boolean (true/false");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetChoice("mode", {"a", "b"}); }), "(one of \"a\", \"b\")");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetDoubleList("l", Range::NonNegative()); }),
             "(a list of numbers >= 0)");
}

TEST(Ini, MissingRequiredSection) {
  EXPECT_EQ(
      ConfigErrorOf([] { Parse("[nodeplacement]\n").Section("node_placement"); }),
      "ini/map.ini: missing required section [node_placement] (the file has [nodeplacement])");
}

// ---------------------------------------------------------------- bad values

// The message for k = `value` in [s]: "... expected <what> (<detail>)".
std::string Expected(const std::string& value, const std::string& what, const std::string& detail) {
  return "ini/map.ini [s] k = \"" + value + "\": expected " + what +
         (detail.empty() ? "" : " (" + detail + ")");
}

TEST(Ini, NumbersMustParseCompletelyAndBeFinite) {
  const auto read = [](const IniSection& s, const std::string& k) {
    s.GetDouble(k, Range::OpenClosed(0, 100));
  };
  const std::string kNumber = "a number in (0, 100]";
  for (const char* value : {"12xyz", "abc", "x12", "0x10", "1 2"}) {
    EXPECT_EQ(ValueError(value, read), Expected(value, kNumber, ""));
  }
  for (const char* value : {"nan", "inf", "-Infinity"}) {
    EXPECT_EQ(ValueError(value, read), Expected(value, kNumber, "must be finite"));
  }
  EXPECT_EQ(ValueError("1e400", read), Expected("1e400", kNumber, "out of the range of a double"));
  EXPECT_EQ(ValueError("", read), Expected("", kNumber, "the value is empty"));
  // Bytes that would garble a terminal are escaped.
  EXPECT_EQ(ValueError("1\x7f", read), Expected("1\\x7f", kNumber, ""));
}

TEST(Ini, IntegersMustBeInt64Literals) {
  const auto read = [](const IniSection& s, const std::string& k) { s.GetInt(k); };
  for (const char* value : {"3.5", "1e3", "0x1g", "12xyz"}) {
    EXPECT_EQ(ValueError(value, read), Expected(value, "an integer", ""));
  }
  for (const char* value : {"9223372036854775808", "-9223372036854775809"}) {
    EXPECT_EQ(ValueError(value, read),
              Expected(value, "an integer", "out of the 64-bit integer range"));
  }
  EXPECT_EQ(ValueError("  ; just a comment", read),
            Expected("", "an integer", "the value is empty"));
  const IniSection s =
      Parse("[s]\nmax = 9223372036854775807\nmin = -9223372036854775808\n").Section("s");
  EXPECT_EQ(s.GetInt("max"), INT64_MAX);
  EXPECT_EQ(s.GetInt("min"), INT64_MIN);
}

TEST(Ini, BadBooleanChoiceAndList) {
  const auto bad_bool = [](const std::string& value, const std::string& detail) {
    EXPECT_EQ(ValueError(value, [](const IniSection& s, const std::string& k) { s.GetBool(k); }),
              Expected(value, "a boolean (true/false, yes/no, on/off, 1/0)", detail));
  };
  bad_bool("maybe", "");
  bad_bool("2", "");
  bad_bool("", "the value is empty");
  EXPECT_EQ(ValueError("Grid",
                       [](const IniSection& s, const std::string& k) {
                         s.GetChoice(k, {"grid", "free"});
                       }),
            Expected("Grid", "one of \"grid\", \"free\"", ""));
  const auto bad_list = [](const std::string& value, const std::string& detail) {
    const auto read = [](const IniSection& s, const std::string& k) {
      s.GetDoubleList(k, Range::Closed(0, 10));
    };
    EXPECT_EQ(ValueError(value, read), Expected(value, "a list of numbers in [0, 10]", detail));
  };
  bad_list("1, x, 3", "element 2 \"x\" is not a number");
  bad_list("1,,2", "element 2 is empty");  // the other cases: Parse.DoubleListElements
}

TEST(Ini, RangeBoundsOpenAndClosed) {
  const IniSection s = Parse("[s]\nzero = 0\nhundred = 100\nabove = 100.5\n").Section("s");
  const Range r = Range::OpenClosed(0, 100);
  EXPECT_EQ(s.GetDouble("hundred", r), 100.0);  // closed end
  EXPECT_EQ(ConfigErrorOf([&] { s.GetDouble("zero", r); }),
            "ini/map.ini [s] zero = \"0\": expected a number in (0, 100]");
  EXPECT_EQ(ConfigErrorOf([&] { s.GetDouble("above", r); }),
            "ini/map.ini [s] above = \"100.5\": expected a number in (0, 100]");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetDouble("hundred", Range::ClosedOpen(0, 100)); }),
             "expected a number in [0, 100)");
  EXPECT_EQ(s.GetDouble("zero", Range::ClosedOpen(0, 100)), 0.0);
  EXPECT_HAS(ConfigErrorOf([&] { s.GetDouble("zero", Range::Positive()); }),
             "expected a number > 0");
  EXPECT_HAS(ConfigErrorOf([&] { s.GetInt("hundred", Range::LessThan(10)); }),
             "hundred = \"100\": expected an integer < 10");
}

// ------------------------------------------------------------- bad structure

TEST(Ini, DuplicateKeysAndSectionsAreErrors) {
  EXPECT_EQ(ConfigErrorOf([] { Parse("[s]\nk = 1\nk = 2\n"); }),
            "ini/map.ini [s] k: duplicate key (already set as \"k\"; MRPT would silently keep "
            "the last value)");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\nSpeed = 1\nspeed = 2\n"); }),
             "[s] speed: duplicate key (already set as \"Speed\"");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\na = 1\n[t]\n[s]\nb = 2\n"); }),
             "ini/map.ini: duplicate section [s]");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\n[S]\n"); }), "duplicate section [S] (already [s]");
}

TEST(Ini, MalformedLinesAreErrors) {
  EXPECT_EQ(ConfigErrorOf([] { Parse("[s]\njust words\n"); }),
            "ini/map.ini [s]: malformed line \"just words\" (expected \"key = value\", "
            "\"[section]\" or a comment)");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\n= 5\n"); }), "malformed line \"= 5\"");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s\nk = 1\n"); }),
             "ini/map.ini: malformed section header \"[s\"");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[]\n"); }), "malformed section header");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s] junk\n"); }), "malformed section header");
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\n@unknown thing\n"); }), "malformed line");
  // MRPT 2.5.8 has no @include and would silently skip the line.
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\n@include common.ini\n"); }),
             "ini/map.ini [s]: \"@include common.ini\": @include is not supported");
  EXPECT_HAS(ConfigErrorOf([] { Parse(std::string("[s]\nk = 1\0x", 11)); }),
             "ini/map.ini: NUL byte at offset 9");
}

// --------------------------------------------------------------------- files

TEST(IniLoad, UnreadableFileNamesThePath) {
  const std::string path = "/nonexistent/evermap/missing.ini";
  EXPECT_EQ(ConfigErrorOf([&] { IniFile::Load(path); }),
            path + ": no such file, expected an INI configuration file");
  EXPECT_EQ(ConfigErrorOf([] { IniFile::Load("/tmp"); }), "/tmp: is a directory, expected an INI configuration file");
}

// Issue 18 row 18 / item 3: the INI text budget (kIniTextLimits: lines of
// 4096 bytes, 16 MiB in all) and names echoed cut (text.h ShownText).
TEST(IniLoad, TextIsBoundedByLineAndSize) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("evermap_test_ini_budget_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "big.ini").string();
  std::ofstream(path) << "[s]\n" << std::string(10 << 20, 'k') << " = 1\n";
  std::string msg = ConfigErrorOf([&] { IniFile::Load(path); });
  EXPECT_EQ(msg, path + ":2: a line longer than 4096 bytes; expected \"key = value\", \"[section]\" or a comment");
  {
    std::ofstream big(path);
    for (int i = 0; i < 17 * 1024; ++i) big << "; " << std::string(1021, 'c') << "\n";  // 17 MiB of comments
  }
  msg = ConfigErrorOf([&] { IniFile::Load(path); });
  EXPECT_HAS(msg, path + ": more than 16777216 bytes, the most an INI file may hold (read up to line 16385)");
  // /dev/zero is one endless line.
  EXPECT_HAS(ConfigErrorOf([] { IniFile::Load("/dev/zero"); }), "/dev/zero:1: a line longer than 4096 bytes");
  std::filesystem::remove_all(dir);
  // The same budget applies to text parsed from memory.
  EXPECT_HAS(ConfigErrorOf([] { Parse("[s]\nk = " + std::string(5000, 'v') + "\n"); }),
             "ini/map.ini:2: a line longer than 4096 bytes");
}

TEST(Ini, LongNamesAreEchoedCut) {
  const std::string key(4000, 'k');
  const std::string shown = std::string(80, 'k') + "\u2026 (4000 bytes)";
  // Unknown key.
  const IniFile ini = Parse("[s]\n" + key + " = 1\n");
  ini.Section("s");
  std::string msg = ConfigErrorOf([&] { ini.ExpectAllConsumed(); });
  EXPECT_EQ(msg, "ini/map.ini [s] " + shown + " = \"1\": unknown key");
  // Duplicate key and section.
  msg = ConfigErrorOf([&] { Parse("[s]\n" + key + " = 1\n" + key + " = 2\n"); });
  EXPECT_EQ(msg, "ini/map.ini [s] " + shown + ": duplicate key (already set as \"" + shown +
                     "\"; MRPT would silently keep the last value)");
  const std::string section(3000, 's');
  msg = ConfigErrorOf([&] { Parse("[" + section + "]\n[" + section + "]\n"); });
  EXPECT_HAS(msg, "duplicate section [" + std::string(80, 's') + "\u2026 (3000 bytes)]");
  EXPECT_LT(msg.size(), 400u);
  // A long value is cut the same way (QuoteValue).
  msg = ConfigErrorOf([&] { Parse("[s]\nk = " + std::string(3000, '9') + "x\n").Section("s").GetDouble("k"); });
  EXPECT_HAS(msg, "k = \"" + std::string(80, '9') + "\"\u2026 (3001 bytes): expected a number");
}

TEST(IniLoad, LoadsAFileAndNamesItInMessages) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("evermap_test_ini_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "map.ini").string();
  {
    std::ofstream out(path);
    out << "[node_placement]\nspacing_m = 2\nspacng_m = 3\n";
  }
  const IniFile ini = IniFile::Load(path);
  EXPECT_EQ(ini.source(), path);
  EXPECT_EQ(ini.Section("node_placement").GetDouble("spacing_m"), 2.0);
  EXPECT_HAS(ConfigErrorOf([&] { ini.ExpectAllConsumed(); }),
             path + " [node_placement] spacng_m = \"3\": unknown key");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace evermap::config
