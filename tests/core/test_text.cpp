#include "evermap/core/text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace evermap {
namespace {

TEST(Text, PrintableKeepsAsciiAndEscapesTheRest) {
  EXPECT_EQ(Printable("LASER_1 front"), "LASER_1 front");
  EXPECT_EQ(Printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(Printable("CAc\xf4ion\n"), "CAc\\xf4ion\\x0a");
  EXPECT_EQ(Printable("back\\slash"), "back\\x5cslash");
  EXPECT_EQ(Printable(""), "");
}

std::string Printf(double v, int decimals) {
  std::vector<char> buf(400);
  std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
  return buf.data();
}

TEST(Text, FormatFixedRoundsLikePrintf) {
  EXPECT_EQ(FormatFixed(2.0, 2), "2.00");
  EXPECT_EQ(FormatFixed(-0.125, 2), "-0.12");  // ties to even on the exact binary value
  EXPECT_EQ(FormatFixed(0.375, 2), "0.38");
  EXPECT_EQ(FormatFixed(19.95, 1), "19.9");    // 19.95 is 19.9499999... in binary
  EXPECT_EQ(FormatFixed(1234.5678, 0), "1235");
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-8, 12), decimals(0, 6);
  for (int i = 0; i < 5000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = decimals(rng);
    ASSERT_EQ(FormatFixed(v, d), Printf(v, d)) << v << " " << d;
  }
}

TEST(Text, FormatFixedHasNoLengthLimit) {
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(FormatFixed(big, 3), Printf(big, 3));
  EXPECT_EQ(FormatFixed(-big, 17).size(), Printf(-big, 17).size());
  EXPECT_EQ(FormatFixed(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(FormatFixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
  EXPECT_EQ(FormatFixed(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
}

}  // namespace
}  // namespace evermap
