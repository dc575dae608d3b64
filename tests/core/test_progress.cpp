#include "evermap/core/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "evermap/core/logging.h"

namespace evermap {
namespace {

TEST(Progress, FormatsKnownTotals) {
  EXPECT_EQ(FormatProgressLine("scan", 50, 200, 2.0, "entries"),
            "scan: 25% (50/200 entries) 2.0 s, ~6.0 s left");
  EXPECT_EQ(FormatProgressLine("scan", 200, 200, 90.0), "scan: 100% (200/200) 1m30s");
}

TEST(Progress, FormatsUnknownTotals) {
  EXPECT_EQ(FormatProgressLine("read", 1234, 0, 0.5, "entries"), "read: 1234 entries 0.5 s");
}

std::string Captured(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  return text;
}

TEST(Progress, DisabledLinePrintsNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line("work", 10, /*enabled=*/false, "", f);
    for (int i = 0; i <= 10; ++i) line.Update(i);
  }
  EXPECT_EQ(Captured(f), "");
  std::fclose(f);
}

TEST(Progress, EnabledLineRedrawsInPlaceAndClears) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line("work", 10, /*enabled=*/true, "", f);
    line.Update(3);
  }
  const std::string text = Captured(f);
  EXPECT_EQ(text.rfind("\rwork: 30% (3/10)", 0), 0u) << text;
  EXPECT_NE(text.find("\r\x1b[K", 5), std::string::npos) << "line not cleared";
  std::fclose(f);
}

TEST(Progress, NewLabelAppearsAtTheFirstDraw) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line("work", 10, /*enabled=*/true, "", f);
    line.set_label("work (static 2/5)");
    line.Update(4);
  }
  const std::string text = Captured(f);
  EXPECT_EQ(text.rfind("\rwork (static 2/5): 40% (4/10)", 0), 0u) << text;
  std::fclose(f);
}

TEST(Logging, LevelsFollowFlags) {
  EXPECT_EQ(LogLevelFromFlags(0, true), LogLevel::kError);
  EXPECT_EQ(LogLevelFromFlags(3, true), LogLevel::kError);
  EXPECT_EQ(LogLevelFromFlags(0, false), LogLevel::kWarn);
  EXPECT_EQ(LogLevelFromFlags(1, false), LogLevel::kInfo);
  EXPECT_EQ(LogLevelFromFlags(2, false), LogLevel::kDebug);
}

TEST(Logging, WritesOnlyEnabledLevels) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Logger log(LogLevel::kInfo, f);
  log.Debug("hidden");
  log.Info("shown");
  log.Error("bad");
  EXPECT_EQ(Captured(f), "[evermap] info: shown\n[evermap] error: bad\n");
  std::fclose(f);
}

}  // namespace
}  // namespace evermap
