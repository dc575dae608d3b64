// The option table (option_table.h): one declaration per key drives reading
// and validation, defaults come from the struct, units convert both ways.
#include "evermap/core/option_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "error_messages.h"
#include "evermap/core/options.h"

namespace evermap::config {
namespace {

using evermap::testing::ConfigErrorOf;

enum class Mode { kGrid, kFree };
constexpr double kDegPerSecond = std::numbers::pi / 180.0;

// A component's options declared the way option_table.h tells every one to.
struct SurveyOptions {
  double spacing_m = 2.0;
  double min_gap_m = 0.5;
  double heading_rad = 0.25;                    // key heading_deg
  double turn_rate_rad_s = 1.0;                 // key turn_rate_deg_s
  int max_nodes = 1000;
  uint64_t seed = 7;
  bool optimise = true;
  std::string label = "SURVEY";
  Mode mode = Mode::kFree;
  std::vector<double> periods_s = {60.0, 3600.0};

  static SurveyOptions FromConfig(const IniSection& s);
  std::optional<std::string> Validate() const;
};

const OptionTable<SurveyOptions>& SurveyTable() {
  static const OptionTable<SurveyOptions> table = {
      Number("spacing_m", &SurveyOptions::spacing_m, Range::OpenClosed(0, 100)),
      Number("min_gap_m", &SurveyOptions::min_gap_m, Range::NonNegative()),
      Angle("heading_deg", &SurveyOptions::heading_rad, Range::Closed(-180, 180)),
      Scaled("turn_rate_deg_s", "turn_rate_rad_s", &SurveyOptions::turn_rate_rad_s,
             Range::OpenClosed(0, 720), kDegPerSecond),
      Integer("max_nodes", &SurveyOptions::max_nodes, Range::Closed(1, 5000)),
      Integer("seed", &SurveyOptions::seed, Range::NonNegative()),
      Flag("optimise", &SurveyOptions::optimise),
      Text("label", &SurveyOptions::label),
      Choice("mode", &SurveyOptions::mode, {{"grid", Mode::kGrid}, {"free", Mode::kFree}}),
      Numbers("periods_s", &SurveyOptions::periods_s, Range::Positive()),
  };
  return table;
}

SurveyOptions SurveyOptions::FromConfig(const IniSection& s) { return ReadOptions(s, SurveyTable()); }

std::optional<std::string> SurveyOptions::Validate() const {
  return ValidateOptions(*this, SurveyTable())
      .Check(min_gap_m < spacing_m, "min_gap_m", min_gap_m, "must be < spacing_m")
      .Error();
}

IniFile Parse(const std::string& text) { return IniFile::FromString(text, "ini/survey.ini"); }

SurveyOptions Load(const std::string& body) {
  const IniFile ini = Parse("[survey]\n" + body);
  SurveyOptions o = LoadOptions<SurveyOptions>(ini.Section("survey"));
  ini.ExpectAllConsumed();
  return o;
}

std::string LoadError(const std::string& body) {
  return ConfigErrorOf([&] { Load(body); });
}

TEST(OptionTable, AbsentKeysKeepTheStructDefaultsExactly) {
  const SurveyOptions o = Load("");
  const SurveyOptions d;
  EXPECT_EQ(o.spacing_m, d.spacing_m);
  EXPECT_EQ(o.min_gap_m, d.min_gap_m);
  // No degree literal round trip: the radians of the struct, bit for bit.
  EXPECT_EQ(o.heading_rad, d.heading_rad);
  EXPECT_EQ(o.turn_rate_rad_s, d.turn_rate_rad_s);
  EXPECT_EQ(o.max_nodes, d.max_nodes);
  EXPECT_EQ(o.seed, d.seed);
  EXPECT_EQ(o.optimise, d.optimise);
  EXPECT_EQ(o.label, d.label);
  EXPECT_EQ(o.mode, d.mode);
  EXPECT_EQ(o.periods_s, d.periods_s);
}

TEST(OptionTable, ExplicitDefaultsReplaceTheInitialisers) {
  SurveyOptions defaults;
  defaults.spacing_m = 7.0;
  defaults.mode = Mode::kGrid;
  const IniFile ini = Parse("[survey]\nmax_nodes = 5\n");
  const SurveyOptions o = ReadOptions(ini.Section("survey"), SurveyTable(), defaults);
  EXPECT_EQ(o.spacing_m, 7.0);
  EXPECT_EQ(o.mode, Mode::kGrid);
  EXPECT_EQ(o.max_nodes, 5);
}

TEST(OptionTable, ReadsEveryKind) {
  const SurveyOptions o = Load(
      "spacing_m = 4\nmin_gap_m = 1\nheading_deg = 90\nturn_rate_deg_s = 180\nmax_nodes = 12\n"
      "seed = 9\noptimise = no\nlabel = LIDAR\nmode = grid\nperiods_s = 1, 2 3\n");
  EXPECT_EQ(o.spacing_m, 4.0);
  EXPECT_EQ(o.min_gap_m, 1.0);
  EXPECT_EQ(o.heading_rad, std::numbers::pi / 2);
  EXPECT_EQ(o.turn_rate_rad_s, 180 * kDegPerSecond);
  EXPECT_EQ(o.max_nodes, 12);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_FALSE(o.optimise);
  EXPECT_EQ(o.label, "LIDAR");
  EXPECT_EQ(o.mode, Mode::kGrid);
  EXPECT_EQ(o.periods_s, (std::vector<double>{1, 2, 3}));
}

TEST(OptionTable, OutOfRangeValuesNameFileSectionKeyAndRange) {
  EXPECT_EQ(LoadError("spacing_m = 200\n"),
            "ini/survey.ini [survey] spacing_m = \"200\": expected a number in (0, 100]");
  EXPECT_EQ(LoadError("max_nodes = 0\n"),
            "ini/survey.ini [survey] max_nodes = \"0\": expected an integer in [1, 5000]");
  // The range of an angle is stated in the file's unit.
  EXPECT_EQ(LoadError("heading_deg = 270\n"),
            "ini/survey.ini [survey] heading_deg = \"270\": expected an angle (degrees) in "
            "[-180, 180]");
  EXPECT_EQ(LoadError("turn_rate_deg_s = 0\n"),
            "ini/survey.ini [survey] turn_rate_deg_s = \"0\": expected a number in (0, 720]");
  EXPECT_EQ(LoadError("mode = dynamic\n"),
            "ini/survey.ini [survey] mode = \"dynamic\": expected one of \"grid\", \"free\"");
  EXPECT_EQ(LoadError("periods_s = 1, -2\n"),
            "ini/survey.ini [survey] periods_s = \"1, -2\": expected a list of numbers > 0 "
            "(element 2 \"-2\" is out of range)");
  EXPECT_EQ(LoadError("seed = 12xyz\n"),
            "ini/survey.ini [survey] seed = \"12xyz\": expected an integer >= 0");
  // The cross-field rule after the table, through LoadOptions.
  EXPECT_EQ(LoadError("spacing_m = 1\nmin_gap_m = 1\n"),
            "ini/survey.ini [survey]: min_gap_m = 1: must be < spacing_m");
}

TEST(OptionTable, UnknownKeysStayUnreadForExpectAllConsumed) {
  EXPECT_EQ(LoadError("headng_deg = 3\n"),
            "ini/survey.ini [survey] headng_deg = \"3\": unknown key (did you mean "
            "\"heading_deg\"?)");
}

TEST(OptionTable, AnglesConvertBothWays) {
  // File degrees -> code radians, exactly as IniSection::GetAngleDeg.
  const IniFile ini = Parse("[a]\nx_deg = 1.5\n");
  const double via_getter = ini.Section("a").GetAngleDeg("x_deg");
  EXPECT_EQ(Load("heading_deg = 1.5\n").heading_rad, via_getter);
  for (double deg = -180.0; deg <= 180.0; deg += 0.37) {
    const std::string text = FormatNumber(deg);
    const IniFile one = Parse("[a]\nx_deg = " + text + "\n");
    EXPECT_EQ(internal::AngleDegToRad(deg), one.Section("a").GetAngleDeg("x_deg")) << text;
  }
  // Code radians are validated against the degree range converted to
  // radians, named by the member.
  SurveyOptions o;
  o.heading_rad = 4.0;
  EXPECT_EQ(o.Validate(),
            "heading_rad = 4: must be a number in [-3.141592653589793, 3.141592653589793]");
  // A value on a bound in the file is on the bound in code, and passes.
  EXPECT_EQ(Load("heading_deg = 180\n").heading_rad, std::numbers::pi);
  EXPECT_EQ(Load("heading_deg = -180\n").heading_rad, -std::numbers::pi);
}

TEST(OptionTable, ScaledUnitsConvertBothWays) {
  EXPECT_EQ(Load("turn_rate_deg_s = 720\n").turn_rate_rad_s, 720 * kDegPerSecond);
  SurveyOptions o;
  o.turn_rate_rad_s = 13.0;
  EXPECT_EQ(o.Validate(), "turn_rate_rad_s = 13: must be a number in (0, 12.566370614359172]");
  o.turn_rate_rad_s = 720 * kDegPerSecond;
  EXPECT_EQ(o.Validate(), std::nullopt);
}

TEST(OptionTable, ValidateCatchesBadValuesSetInCode) {
  EXPECT_EQ(SurveyOptions{}.Validate(), std::nullopt);
  auto error_with = [](auto change) {
    SurveyOptions o;
    change(o);
    return o.Validate().value_or("valid");
  };
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.spacing_m = 0; }),
            "spacing_m = 0: must be a number in (0, 100]");
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.max_nodes = 0; }),
            "max_nodes = 0: must be a number in [1, 5000]");
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.mode = static_cast<Mode>(7); }),
            "mode = 7: must be grid or free");
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.periods_s = {1, -1}; }),
            "periods_s = [1, -1]: each element must be a number > 0");
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.min_gap_m = 3; }),
            "min_gap_m = 3: must be < spacing_m");
  // Table order first, then the cross-field rules; the first failure wins.
  EXPECT_EQ(error_with([](SurveyOptions& o) {
              o.min_gap_m = 3;
              o.max_nodes = -1;
            }),
            "max_nodes = -1: must be a number in [1, 5000]");
  EXPECT_EQ(error_with([](SurveyOptions& o) { o.min_gap_m = -1; }),
            "min_gap_m = -1: must be a number >= 0");
}

TEST(OptionTable, ThrowIfInvalidNamesWhere) {
  SurveyOptions o;
  o.spacing_m = -1;
  EXPECT_EQ(ConfigErrorOf([&] { ThrowIfInvalid(o, "survey options"); }),
            "survey options: spacing_m = -1: must be a number in (0, 100]");
}

TEST(OptionTable, DefaultBreakingItsOwnRuleIsAProgrammingError) {
  SurveyOptions defaults;
  defaults.spacing_m = 500;
  const IniFile ini = Parse("[survey]\n");
  try {
    ReadOptions(ini.Section("survey"), SurveyTable(), defaults);
    ADD_FAILURE() << "no logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "ini/survey.ini [survey] spacing_m: default spacing_m = 500: must be a number in "
              "(0, 100]");
  }
  defaults = SurveyOptions{};
  defaults.mode = static_cast<Mode>(9);
  EXPECT_THROW(ReadOptions(ini.Section("survey"), SurveyTable(), defaults), std::logic_error);
  // Angle() keys must say their unit.
  EXPECT_THROW(Angle("heading", &SurveyOptions::heading_rad, Range::Any()), std::logic_error);
}

TEST(OptionTable, RequiredReadingNeedsEveryKey) {
  const IniFile ini = Parse("[survey]\nspacing_m = 3\n");
  const OptionTable<SurveyOptions> table = {
      Number("spacing_m", &SurveyOptions::spacing_m, Range::OpenClosed(0, 100)),
      Integer("max_nodes", &SurveyOptions::max_nodes, Range::Closed(1, 5000)),
  };
  EXPECT_EQ(ConfigErrorOf([&] { ReadRequiredOptions(ini.Section("survey"), table); }),
            "ini/survey.ini [survey]: missing required key \"max_nodes\" (an integer in [1, "
            "5000])");
  const IniFile full = Parse("[survey]\nspacing_m = 3\nmax_nodes = 4\n");
  const SurveyOptions o = ReadRequiredOptions(full.Section("survey"), table);
  EXPECT_EQ(o.spacing_m, 3.0);
  EXPECT_EQ(o.max_nodes, 4);
  EXPECT_EQ(o.label, "SURVEY");  // not in the table: the initialiser
}

TEST(OptionTable, CustomEntriesReadAndCheckInTableOrder) {
  struct Box {
    double w = 1, h = 2;
  };
  const OptionTable<Box> table = {
      Number("w", &Box::w, Range::Positive()),
      Custom<Box>(
          "size",
          [](const IniSection& s, Box& b) {
            const std::vector<double> v = s.GetDoubleList("size", Range::Positive());
            b.h = v.at(0);
          },
          [](const Box& b, Validator& v) { v.Check(b.h < 10, "size", b.h, "must be < 10"); }),
  };
  const IniFile ini = Parse("[box]\nw = 3\nsize = 12\n");
  const Box b = ReadOptions(ini.Section("box"), table);
  EXPECT_EQ(b.w, 3.0);
  EXPECT_EQ(b.h, 12.0);
  EXPECT_EQ(ValidateOptions(b, table).Error(), "size = 12: must be < 10");
}

}  // namespace
}  // namespace evermap::config
