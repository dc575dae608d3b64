#include "evermap/spectral/timeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "evermap/core/error.h"
#include "test_files.h"

namespace evermap::spectral {
namespace {

std::string ErrorOf(std::string_view text, const TimelineFormat& format = {}) {
  try {
    ParseTimeline(text, "door.txt", format);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Timeline, ParsesTimedLinesWithComments) {
  const Timeline tl = ParseTimeline("# door\n0 0\n10 1  # opened\n\n20 0.25\n", "x", {});
  ASSERT_EQ(tl.size(), 3u);
  EXPECT_EQ(tl.times_s, (std::vector<double>{0, 10, 20}));
  EXPECT_EQ(tl.values, (std::vector<double>{0, 1, 0.25}));
  EXPECT_FALSE(tl.binary);
  ASSERT_TRUE(tl.sample_period_s.has_value());
  EXPECT_DOUBLE_EQ(*tl.sample_period_s, 10.0);
  EXPECT_EQ(tl.t0_s, 0.0);
}

TEST(Timeline, IrregularTimesHaveNoGrid) {
  const Timeline tl = ParseTimeline("0 0\n10 1\n25 1\n", "x", {});
  EXPECT_TRUE(tl.binary);
  EXPECT_FALSE(tl.sample_period_s.has_value());
}

TEST(Timeline, OneStatePerLineUsesTheGridAndUnknowns) {
  TimelineFormat f;
  f.sample_period_s = 60.0;
  f.t0_s = 3600.0;
  const Timeline tl = ParseTimeline("0\n1\n?\r\n1\n", "x", f);
  ASSERT_EQ(tl.size(), 4u);
  EXPECT_EQ(tl.times_s[3], 3600.0 + 180.0);
  EXPECT_TRUE(std::isnan(tl.values[2]));
  EXPECT_TRUE(tl.binary);
  EXPECT_EQ(*tl.sample_period_s, 60.0);
}

TEST(Timeline, MalformedLinesNameFileLineAndExpectation) {
  EXPECT_NE(ErrorOf("0 0\n1 2\n").find("door.txt:2: \"1 2\": expected"), std::string::npos);
  EXPECT_NE(ErrorOf("0 0\nabc 1\n").find("door.txt:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("0 0\n5\n").find("door.txt:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("0 0\n1 1x\n").find("door.txt:2:"), std::string::npos);
  EXPECT_NE(ErrorOf("0 nan\n").find("door.txt:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("1e400 1\n").find("door.txt:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("5 0\n5 1\n").find("strictly increase"), std::string::npos);
  EXPECT_NE(ErrorOf("5 0\n4 1\n").find("door.txt:2:"), std::string::npos);
  TimelineFormat f;
  f.sample_period_s = 1.0;
  EXPECT_NE(ErrorOf("0\n1\n0 1\n", f).find("door.txt:3:"), std::string::npos);
  EXPECT_NE(ErrorOf("0\n-0.5\n", f).find("door.txt:2:"), std::string::npos);
}

TEST(Timeline, ReadsTheShippedDoorWeek) {
  TimelineFormat f;
  f.sample_period_s = 1.0;
  const auto path = evermap::testing::SourceDir() / "tests/data/door-1hz/week.txt";
  const Timeline tl = ReadTimeline(path.string(), f);
  ASSERT_EQ(tl.size(), 604800u);
  double sum = 0;
  for (double v : tl.values) sum += v;
  EXPECT_NEAR(sum / static_cast<double>(tl.size()), 0.2576, 5e-5);  // README: mean 0.2576
}

// Issue 18 rows 7, 9, 13, 14, 15: bounded input, finite times in range,
// no empty timelines.
TEST(Timeline, AbsurdTimesAndGridsAreErrorsNamingTheLineOrValue) {
  EXPECT_NE(ErrorOf("-1e308 0\n0 1\n10 0\n").find("door.txt:1:"), std::string::npos);
  EXPECT_NE(ErrorOf("-1e308 0\n0 1\n").find("a time within"), std::string::npos);
  EXPECT_NE(ErrorOf("0 0\n2e11 1\n").find("door.txt:2:"), std::string::npos);
  TimelineFormat f;
  f.sample_period_s = 1e308;
  EXPECT_THROW(ParseTimeline("0\n1\n", "x", f), UsageError);
  EXPECT_NE(ErrorOf("0\n1\n", f).find("sample period 1e+308 s"), std::string::npos);
  f.sample_period_s = std::nan("");
  EXPECT_THROW(ParseTimeline("0\n1\n", "x", f), UsageError);
  f.sample_period_s = 1.0;
  f.t0_s = std::nan("");
  EXPECT_NE(ErrorOf("0\n", f).find("t0 nan s"), std::string::npos);
  f.t0_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ParseTimeline("0\n", "x", f), UsageError);
  // A grid that runs out of the time range.
  f.t0_s = 0.0;
  f.sample_period_s = 1e9;
  TimelineLimits small;
  small.max_abs_time_s = 2.5e9;
  EXPECT_NO_THROW(ParseTimeline("0\n1\n0\n", "x", f, small));
  try {
    ParseTimeline("0\n1\n0\n1\n", "x", f, small);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("x:4:"), std::string::npos) << e.what();
  }
}

TEST(Timeline, EmptyInputIsAnError) {
  EXPECT_NE(ErrorOf("").find("door.txt: no samples"), std::string::npos);
  EXPECT_NE(ErrorOf("# only a comment\n\n   \n").find("no samples"), std::string::npos);
  TimelineFormat f;
  f.sample_period_s = 1.0;
  EXPECT_THROW(ParseTimeline("", "x", f), DataError);
}

TEST(Timeline, LinesAndFilesHaveBudgets) {
  TimelineLimits limits;
  limits.max_line_bytes = 16;
  EXPECT_NO_THROW(ParseTimeline("0 0\n1 1\n", "x", {}, limits));
  try {
    ParseTimeline("0 0\n1 1 # a long comment here\n", "x", {}, limits);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("x:2: a line longer than 16 bytes"), std::string::npos) << e.what();
  }
  limits = {};
  limits.max_bytes = 8;
  EXPECT_THROW(ParseTimeline("0 0\n1 1\n2 0\n", "x", {}, limits), DataError);
}

// An endless stream stops at the line budget, after reading 4 KiB plus one
// chunk, never the whole stream.
TEST(Timeline, EndlessStreamStopsAtTheFirstLongLine) {
  try {
    ReadTimeline("/dev/zero", {});
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero:1: a line longer than 4096 bytes"), std::string::npos)
        << e.what();
  }
  TimelineFormat f;
  f.sample_period_s = 1.0;
  EXPECT_THROW(ReadTimeline("/dev/zero", f), DataError);
}

TEST(Timeline, FileReaderAgreesWithTheTextParser) {
  const evermap::testing::TempDir dir;
  const auto path = dir / "t.txt";
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i * 10) + " " + (i % 3 == 0 ? "1" : "0") + "\n";
  text += "200000 1";  // no final newline
  std::ofstream(path) << text;
  const Timeline a = ReadTimeline(path.string(), {});
  const Timeline b = ParseTimeline(text, path.string(), {});
  EXPECT_EQ(a.times_s, b.times_s);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.sample_period_s, b.sample_period_s);
  EXPECT_EQ(a.size(), 20001u);
  // A directory is named as such.
  try {
    ReadTimeline(dir.path().string(), {});
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(Timeline, MissingFileIsAnIoError) {
  EXPECT_THROW(ReadTimeline("/nonexistent/door.txt", {}), IoError);
}

}  // namespace
}  // namespace evermap::spectral
