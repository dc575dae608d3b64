#include "evermap/core/options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "error_messages.h"

namespace evermap::config {
namespace {

using evermap::testing::ConfigErrorOf;

// A component's options written the way options.h tells every component to.
struct PlacementOptions {
  double spacing_m = 2.0;
  double min_gap_m = 0.5;
  double heading_rad = 0.0;
  int64_t max_nodes = 1000;
  std::string mode = "grid";

  static PlacementOptions FromConfig(const IniSection& s) {
    PlacementOptions o;
    o.spacing_m = s.GetDouble("spacing_m", o.spacing_m, Range::OpenClosed(0, 100));
    o.min_gap_m = s.GetDouble("min_gap_m", o.min_gap_m, Range::NonNegative());
    o.heading_rad = s.GetAngleDeg("heading_deg", 0.0, Range::Closed(-180, 180));
    o.max_nodes = s.GetInt("max_nodes", o.max_nodes, Range::Positive());
    o.mode = s.GetChoice("mode", {"grid", "free"}, o.mode);
    return o;
  }

  std::optional<std::string> Validate() const {
    return Validator()
        .CheckRange("spacing_m", spacing_m, Range::OpenClosed(0, 100))
        .Check(min_gap_m < spacing_m, "min_gap_m", min_gap_m,
               "must be < spacing_m (" + FormatNumber(spacing_m) + ")")
        .CheckRange("max_nodes", static_cast<double>(max_nodes), Range::Positive())
        .Check(mode == "grid" || mode == "free", "mode", mode, "must be \"grid\" or \"free\"")
        .Error();
  }
};

IniFile Parse(const std::string& text) { return IniFile::FromString(text, "ini/map.ini"); }

// ---------------------------------------------------------------- pattern

TEST(Options, LoadOptionsReadsAndValidates) {
  const IniFile ini = Parse("[placement]\nspacing_m = 4\nheading_deg = 90\nmode = free\n");
  const auto o = LoadOptions<PlacementOptions>(ini.Section("placement"));
  EXPECT_EQ(o.spacing_m, 4.0);
  EXPECT_EQ(o.min_gap_m, 0.5);  // default
  EXPECT_EQ(o.heading_rad, std::numbers::pi / 2);
  EXPECT_EQ(o.max_nodes, 1000);
  EXPECT_EQ(o.mode, "free");
  EXPECT_NO_THROW(ini.ExpectAllConsumed());
}

TEST(Options, LoadOptionsNamesFileSectionFieldValueAndRule) {
  const IniFile ini = Parse("[placement]\nspacing_m = 2\nmin_gap_m = 3\n");
  EXPECT_EQ(ConfigErrorOf([&] { LoadOptions<PlacementOptions>(ini.Section("placement")); }),
            "ini/map.ini [placement]: min_gap_m = 3: must be < spacing_m (2)");
}

TEST(Options, PerKeyErrorsFromFromConfigKeepTheirLocation) {
  const IniFile ini = Parse("[placement]\nmax_nodes = 2.5\n");
  EXPECT_EQ(ConfigErrorOf([&] { LoadOptions<PlacementOptions>(ini.Section("placement")); }),
            "ini/map.ini [placement] max_nodes = \"2.5\": expected an integer > 0");
}

TEST(Options, ValidateGuardsOptionsBuiltInCode) {
  PlacementOptions o;
  EXPECT_EQ(o.Validate(), std::nullopt);
  o.spacing_m = -1;
  EXPECT_EQ(o.Validate(), "spacing_m = -1: must be a number in (0, 100]");
  EXPECT_EQ(ConfigErrorOf([&] { ThrowIfInvalid(o, "--spacing_m"); }),
            "--spacing_m: spacing_m = -1: must be a number in (0, 100]");
  o.spacing_m = 1;
  o.mode = "spiral";
  EXPECT_EQ(o.Validate(), "mode = \"spiral\": must be \"grid\" or \"free\"");
}

// -------------------------------------------------------------- Validator

TEST(Validator, KeepsOnlyTheFirstViolation) {
  const auto error = Validator()
                         .Check(true, "a", 1, "fine")
                         .Check(false, "b", 2, "must be odd")
                         .Check(false, "c", 3, "never reported")
                         .Error();
  EXPECT_EQ(error, "b = 2: must be odd");
  EXPECT_EQ(Validator().Check(true, "a", 1, "fine").Error(), std::nullopt);
}

TEST(Validator, PrintsEachKindOfValue) {
  EXPECT_EQ(*Validator().Check(false, "d", 0.1, "r").Error(), "d = 0.1: r");
  EXPECT_EQ(*Validator().Check(false, "i", int64_t{-7}, "r").Error(), "i = -7: r");
  EXPECT_EQ(*Validator().Check(false, "u", size_t{7}, "r").Error(), "u = 7: r");
  EXPECT_EQ(*Validator().Check(false, "b", true, "r").Error(), "b = true: r");
  EXPECT_EQ(*Validator().Check(false, "s", std::string("x\"y"), "r").Error(), "s = \"x\\\"y\": r");
  EXPECT_EQ(*Validator().Check(false, "c", "lit", "r").Error(), "c = \"lit\": r");
  EXPECT_EQ(*Validator().Check(false, "v", std::vector<double>{1, 2.5}, "r").Error(),
            "v = [1, 2.5]: r");
}

TEST(Validator, CheckRangeStatesTheRange) {
  EXPECT_EQ(*Validator().CheckRange("rate_hz", 0, Range::Positive()).Error(),
            "rate_hz = 0: must be a number > 0");
  EXPECT_EQ(*Validator().CheckRange("p", 1.5, Range::Closed(0, 1)).Error(),
            "p = 1.5: must be a number in [0, 1]");
  EXPECT_EQ(*Validator().CheckRange("p", std::nan(""), Range::Any()).Error(),
            "p = nan: must be a number");
  EXPECT_EQ(Validator().CheckRange("p", 1, Range::Closed(0, 1)).Error(), std::nullopt);
}

// ------------------------------------------------------------------ Range

TEST(Range, DescribesItself) {
  EXPECT_EQ(Range::Any().Describe(), "a number");
  EXPECT_EQ(Range::Positive().Describe(), "a number > 0");
  EXPECT_EQ(Range::NonNegative().Describe("an integer"), "an integer >= 0");
  EXPECT_EQ(Range::AtMost(5).Describe(), "a number <= 5");
  EXPECT_EQ(Range::LessThan(0.25).Describe(), "a number < 0.25");
  EXPECT_EQ(Range::Closed(-1, 1).Describe(), "a number in [-1, 1]");
  EXPECT_EQ(Range::Between(-1, 1).Describe(), "a number in [-1, 1]");
  EXPECT_EQ(Range::Open(0, 1).Describe(), "a number in (0, 1)");
  EXPECT_EQ(Range::OpenClosed(0, 100).Describe(), "a number in (0, 100]");
  EXPECT_EQ(Range::ClosedOpen(0, 360).Describe(), "a number in [0, 360)");
}

TEST(Range, ContainsHonoursOpenAndClosedEnds) {
  EXPECT_FALSE(Range::OpenClosed(0, 1).Contains(0));
  EXPECT_TRUE(Range::OpenClosed(0, 1).Contains(1));
  EXPECT_TRUE(Range::ClosedOpen(0, 1).Contains(0));
  EXPECT_FALSE(Range::ClosedOpen(0, 1).Contains(1));
  EXPECT_TRUE(Range::Any().Contains(-1e300));
  EXPECT_FALSE(Range::Any().Contains(std::nan("")));
  EXPECT_FALSE(Range::Any().Contains(std::numeric_limits<double>::infinity()));
}

TEST(Range, RejectsNonsenseBounds) {
  EXPECT_THROW(Range::Closed(2, 1), std::logic_error);
  EXPECT_THROW(Range::AtLeast(std::nan("")), std::logic_error);
}

// ---------------------------------------------------------------- parsing

TEST(Parse, DoubleAcceptsOnlyWholeFiniteNumbers) {
  double x = 0;
  EXPECT_EQ(ParseDouble(" -1.5e2 ", x), std::nullopt);
  EXPECT_EQ(x, -150.0);
  EXPECT_EQ(ParseDouble("+.5", x), std::nullopt);
  EXPECT_EQ(x, 0.5);
  for (const char* bad : {"12xyz", "x12", "1.5.2", "0x10", "--1", "+-1", "1,5", "1 2", "+", "."}) {
    EXPECT_EQ(ParseDouble(bad, x), "") << bad;
  }
  EXPECT_EQ(ParseDouble("", x), "the value is empty");
  EXPECT_EQ(ParseDouble("1e400", x), "out of the range of a double");
  for (const char* bad : {"nan", "NAN", "-nan", "inf", "-inf", "Infinity"}) {
    EXPECT_EQ(ParseDouble(bad, x), "must be finite") << bad;
  }
}

TEST(Parse, IntegersAndBooleans) {
  int64_t i = 0;
  EXPECT_EQ(ParseInt("+12", i), std::nullopt);
  EXPECT_EQ(i, 12);
  for (const char* bad : {"12.0", "1e3", "0x10", "0x1g", "- 3", "3.5", "12xyz", "+-1"}) {
    EXPECT_EQ(ParseInt(bad, i), "") << bad;
  }
  EXPECT_EQ(ParseInt("99999999999999999999", i), "out of the 64-bit integer range");
  bool b = false;
  EXPECT_EQ(ParseBool(" ON ", b), std::nullopt);
  EXPECT_TRUE(b);
  EXPECT_EQ(ParseBool("nope", b), "");
  EXPECT_EQ(ParseBool("", b), "the value is empty");
}

TEST(Parse, DoubleListElements) {
  std::vector<double> list;
  EXPECT_EQ(ParseDoubleList("1, 2 ,3 4", Range::Any(), list), std::nullopt);
  EXPECT_EQ(list, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(ParseDoubleList("  ", Range::Any(), list), std::nullopt);
  EXPECT_TRUE(list.empty());
  const Range r = Range::Closed(0, 10);
  EXPECT_EQ(ParseDoubleList("1, x, 3", r, list), "element 2 \"x\" is not a number");
  EXPECT_EQ(ParseDoubleList("1,,2", r, list), "element 2 is empty");
  EXPECT_EQ(ParseDoubleList("1, 2,", r, list), "element 3 is empty");
  EXPECT_EQ(ParseDoubleList(", 1", r, list), "element 1 is empty");
  EXPECT_EQ(ParseDoubleList("1 2 11", r, list), "element 3 \"11\" is out of range");
  EXPECT_EQ(ParseDoubleList("1 nan", r, list), "element 2 \"nan\": must be finite");
  EXPECT_EQ(ParseDoubleList("1e400", r, list), "element 1 \"1e400\": out of the range of a double");
}

// ------------------------------------------------------- message helpers

TEST(Messages, FormatNumberIsShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(100), "100");
  EXPECT_EQ(FormatNumber(-2.5), "-2.5");
  EXPECT_EQ(FormatNumber(1e300), "1e+300");
}

TEST(Messages, QuoteValueEscapesAndTruncates) {
  EXPECT_EQ(QuoteValue("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(QuoteValue(std::string("\x01\n", 2)), "\"\\x01\\x0a\"");
  EXPECT_EQ(QuoteValue(std::string(100, 'z')), "\"" + std::string(80, 'z') + "\"\u2026 (100 bytes)");
}

TEST(Messages, SuggestNameFindsCloseNamesOnly) {
  const std::vector<std::string> known = {"spacing_m", "min_gap_m", "mode"};
  EXPECT_EQ(SuggestName("spacng_m", known), "spacing_m");
  EXPECT_EQ(SuggestName("Spacing_M", known), "spacing_m");
  EXPECT_EQ(SuggestName("mod", known), "mode");
  EXPECT_EQ(SuggestName("completely_else", known), std::nullopt);
  EXPECT_EQ(SuggestName("mode", known), std::nullopt);  // exact names need no hint
}

}  // namespace
}  // namespace evermap::config
