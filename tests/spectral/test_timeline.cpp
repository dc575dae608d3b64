#include "evermap/spectral/timeline.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Timeline, MissingFileIsAnIoError) {
  EXPECT_THROW(ReadTimeline("/nonexistent/door.txt", {}), IoError);
}

}  // namespace
}  // namespace evermap::spectral
