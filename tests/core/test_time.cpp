#include "evermap/core/time.h"

#include <gtest/gtest.h>

#include "evermap/core/error.h"

namespace evermap {
namespace {

TEST(Time, UnixEpochIsTheKnownFiletimeOffset) {
  EXPECT_EQ(ParseIsoUtc("1970-01-01T00:00:00Z"), kUnixEpochTicks);
  EXPECT_EQ(FormatIsoUtc(kUnixEpochTicks), "1970-01-01T00:00:00.000Z");
}

TEST(Time, ParsesTheFormsUsersType) {
  // 2026-11-02 is 20759 days after 1970-01-01.
  const Ticks day = kUnixEpochTicks + int64_t{20759} * 86400 * kTicksPerSecond;
  EXPECT_EQ(ParseIsoUtc("2026-11-02"), day);
  EXPECT_EQ(ParseIsoUtc("2026-11-02T08:00"), day + 8 * 3600 * kTicksPerSecond);
  EXPECT_EQ(ParseIsoUtc("2026-11-02T08:00:30Z"), day + (8 * 3600 + 30) * kTicksPerSecond);
  EXPECT_EQ(ParseIsoUtc("2026-11-02T08:00:30.25"),
            day + (8 * 3600 + 30) * kTicksPerSecond + kTicksPerSecond / 4);
  EXPECT_EQ(FormatIsoUtc(ParseIsoUtc("2026-11-10T12:30")), "2026-11-10T12:30:00.000Z");
}

TEST(Time, RoundTripsThroughText) {
  for (Ticks t : {ParseIsoUtc("2006-01-21T10:11:12.345"), ParseIsoUtc("2024-02-29T23:59:59"),
                  ParseIsoUtc("1601-01-01")}) {
    EXPECT_EQ(ParseIsoUtc(FormatIsoUtc(t)), t);
  }
  EXPECT_EQ(ParseIsoUtc("1601-01-01"), 0);
}

TEST(Time, RejectsMalformedTimesWithTheText) {
  for (const char* bad : {"", "2026", "2026-13-01", "2026-02-30", "2026-11-02T25:00",
                          "2026-11-02T08:60", "2026-11-02x", "2026-11-02T08:00:00.",
                          "tomorrow", "2026-11-02T08"}) {
    try {
      ParseIsoUtc(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos)
          << e.what();
    }
  }
}

TEST(Time, SecondsConversionsRound) {
  EXPECT_DOUBLE_EQ(TicksToSeconds(15'000'000), 1.5);
  EXPECT_EQ(SecondsToTicks(1.5), 15'000'000);
  EXPECT_EQ(SecondsToTicks(-0.25), -2'500'000);
  EXPECT_EQ(SecondsToTicks(1e-7 * 0.6), 1);
}

}  // namespace
}  // namespace evermap
