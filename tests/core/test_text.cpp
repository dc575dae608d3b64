#include "evermap/core/text.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/input_file.h"
#include "evermap/core/text_lines.h"
#include "error_messages.h"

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


// ------------------------------------------------- ShownText (issue 18 row 18)

TEST(Text, ShownTextCutsLongTextAndSaysHowLong) {
  EXPECT_EQ(ShownText("short key"), "short key");
  EXPECT_EQ(ShownText(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(ShownText(std::string(81, 'a')), std::string(80, 'a') + "\u2026 (81 bytes)");
  std::mt19937 rng(18);
  std::string big(10 << 20, ' ');
  for (char& c : big) c = static_cast<char>(rng());  // any byte
  const std::string shown = ShownText(big);
  EXPECT_LE(shown.size(), 4 * kMaxShownBytes + 30);
  EXPECT_NE(shown.find("(10485760 bytes)"), std::string::npos) << shown;
  EXPECT_EQ(shown.substr(0, shown.find("\u2026")), Printable(big.substr(0, kMaxShownBytes)));
}

// ------------------------------------------ bounded text lines (text_lines.h)

class TextFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("evermap_text_lines_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

const TextSource kList{"a list", "one word per line", ""};

std::vector<std::pair<size_t, std::string>> Lines(const std::string& path, const TextLimits& limits = {}) {
  std::vector<std::pair<size_t, std::string>> lines;
  ReadTextLines(path, limits, kList, [&](std::string_view line, size_t no) { lines.emplace_back(no, line); });
  return lines;
}

TEST_F(TextFiles, FileAndMemoryGiveTheSameLines) {
  const std::string text = "a\n\nb\r\nlast";
  const auto from_file = Lines(Write("t.txt", text));
  std::vector<std::pair<size_t, std::string>> from_text;
  ForEachTextLine(text, "t.txt", {}, kList, [&](std::string_view line, size_t no) { from_text.emplace_back(no, line); });
  const std::vector<std::pair<size_t, std::string>> expected = {{1, "a"}, {2, ""}, {3, "b\r"}, {4, "last"}};
  EXPECT_EQ(from_file, expected);
  EXPECT_EQ(from_text, expected);
  EXPECT_TRUE(Lines(Write("empty.txt", "")).empty());
}

TEST_F(TextFiles, LineAndSizeBudgetsNameFileAndLine) {
  TextLimits limits;
  limits.max_line_bytes = 8;
  const std::string path = Write("t.txt", "12345678\n123456789\n");
  EXPECT_EQ(evermap::testing::DataErrorMessage([&] { Lines(path, limits); }),
            path + ":2: a line longer than 8 bytes; expected one word per line");
  EXPECT_EQ(evermap::testing::DataErrorMessage([&] {
              ForEachTextLine("12345678\n123456789", "mem", limits, kList, [](std::string_view, size_t) {});
            }),
            "mem:2: a line longer than 8 bytes; expected one word per line");
  limits = TextLimits{};
  limits.max_bytes = 10;
  EXPECT_EQ(evermap::testing::DataErrorMessage([&] { Lines(path, limits); }),
            path + ": more than 10 bytes, the most a list may hold (read up to line 1)");
  EXPECT_EQ(evermap::testing::DataErrorMessage([&] {
              ForEachTextLine("12345678\n123456789", "mem", limits, kList, [](std::string_view, size_t) {});
            }),
            "mem: 18 bytes, more than the 10 a list may hold");
  // An endless stream stops at the first budget it exceeds.
  EXPECT_EQ(evermap::testing::DataErrorMessage([&] { Lines("/dev/zero"); }),
            "/dev/zero:1: a line longer than 4096 bytes; expected one word per line");
  const std::string bounded = ReadBoundedText(Write("b.txt", "x\ny"), {}, kList);
  EXPECT_EQ(bounded, "x\ny\n");
}

// ------------------------------------------------ input paths (input_file.h)

using evermap::testing::IoErrorMessage;

TEST_F(TextFiles, InputPathsSayWhatIsWrong) {
  const InputRequest rawlog{.expected = "a rawlog file"};
  const std::string dir = dir_.string();
  EXPECT_EQ(IoErrorMessage([&] { OpenInputFile(dir, rawlog); }), dir + ": is a directory, expected a rawlog file");
  EXPECT_EQ(IoErrorMessage([&] { OpenInputFile(dir + "/none", rawlog); }), dir + "/none: no such file, expected a rawlog file");
  const std::string plain = Write("plain", "x");
  EXPECT_EQ(IoErrorMessage([&] { OpenInputFile(plain + "/x", rawlog); }),
            plain + "/x: cannot be opened for reading (Not a directory), expected a rawlog file");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Refused without opening it (opening a FIFO would wait for a writer).
  EXPECT_EQ(IoErrorMessage([&] { OpenInputFile(fifo, rawlog); }), fifo + ": is a FIFO, expected a rawlog file (a regular file)");
  EXPECT_EQ(IoErrorMessage([&] { OpenInputFile("/dev/null", rawlog); }),
            "/dev/null: is a character device, expected a rawlog file (a regular file)");
  const std::string empty = Write("empty", "");
  EXPECT_EQ(evermap::testing::DataErrorMessage(
                [&] { OpenInputFile(empty, {.expected = "a model", .empty_allowed = false}); }),
            empty + ": is empty (0 bytes), expected a model");
  // What is accepted.
  const InputFile regular = OpenInputFile(plain, rawlog);
  EXPECT_TRUE(regular.regular());
  EXPECT_EQ(regular.size(), 1u);
  EXPECT_FALSE(OpenInputFile("/dev/null", {.expected = "a stream", .streams_allowed = true}).regular());
  EXPECT_TRUE(OpenInputFile(empty, rawlog).regular());
  if (::geteuid() != 0) {  // root reads any file
    const std::string locked = Write("locked", "x");
    ::chmod(locked.c_str(), 0);
    EXPECT_EQ(IoErrorMessage([&] { OpenInputFile(locked, rawlog); }),
              locked + ": cannot be opened for reading (Permission denied), expected a rawlog file");
  }
}

}  // namespace
}  // namespace evermap
