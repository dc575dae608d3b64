// Bounded, finite, non-empty input through the spectral commands (issue 18
// rows 7, 9, 10, 11, 13, 14, 15, 16): each case is refused with a message naming
// the file/line or the option, exit 1 (data) or 2 (usage), and no output is
// written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Door(const std::string& name) {
  return ShellQuote((SourceDir() / "tests/data/door-1hz" / name).string());
}

TEST(BoundedInputCli, EndlessInputStopsAtTheLineBudget) {
  TempDir dir;
  const auto out = dir / "m.fre";
  const auto r = Evermap("spectral fit --input /dev/zero --kind nonuniform -o " + ShellQuote(out.string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/dev/zero:1: a line longer than 4096 bytes"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(BoundedInputCli, EmptyTimelinesAreErrorsForBothKinds) {
  TempDir dir;
  std::ofstream(dir / "empty.txt") << "# nothing but a comment\n\n";
  for (const std::string kind : {"nonuniform", "uniform --sample-period 1"}) {
    const auto r = Evermap("spectral fit --input " + ShellQuote((dir / "empty.txt").string()) + " --kind " + kind +
                           " -o " + ShellQuote((dir / "m.fre").string()));
    EXPECT_EQ(r.exit_code, 1) << kind << ": " << r.err;
    EXPECT_NE(r.err.find("no samples"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.fre"));
}

TEST(BoundedInputCli, AbsurdTimesAndPeriodsAreRefused) {
  TempDir dir;
  std::ofstream(dir / "t.txt") << "-1e308 0\n0 1\n3600 0\n";
  auto r = Evermap("spectral fit --input " + ShellQuote((dir / "t.txt").string()) + " --kind nonuniform -o " +
                   ShellQuote((dir / "m.fre").string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("t.txt:1:"), std::string::npos) << r.err;

  r = Evermap("spectral fit --input " + Door("day8.txt") + " --sample-period 1e308 --kind uniform -o " +
              ShellQuote((dir / "m.fre").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("sample period 1e+308 s"), std::string::npos) << r.err;
  for (const std::string t0 : {"nan", "inf"}) {
    r = Evermap("spectral fit --input " + Door("day8.txt") + " --sample-period 1 --t0 " + t0 +
                " --kind uniform -o " + ShellQuote((dir / "m.fre").string()));
    EXPECT_EQ(r.exit_code, 2) << t0 << ": " << r.err;
    EXPECT_NE(r.err.find("t0 " + t0), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.fre"));
}

TEST(BoundedInputCli, PredictionTimesMustBeFiniteAndInRange) {
  TempDir dir;
  const std::string model = ShellQuote((dir / "door.fre").string());
  auto r = Evermap("spectral fit --input " + Door("day8.txt") + " --sample-period 1 --kind uniform --order 2 -o " +
                   model);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string from : {"nan", "1e308", "-inf"}) {
    r = Evermap("spectral predict --model " + model + " --from " + from + " --to 1e308 --step 1");
    EXPECT_EQ(r.exit_code, 2) << from << ": " << r.err;
    EXPECT_NE(r.err.find("--from"), std::string::npos) << r.err;
  }
  r = Evermap("spectral predict --model " + model + " --from 0 --to 10 --step nan");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--step"), std::string::npos) << r.err;
  // In range, every prediction is a number in [0, 1].
  r = Evermap("spectral predict --model " + model + " --from -9e10 --to 9e10 --step 1e10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  double t = 0, p = 0;
  int n = 0;
  while (lines >> t >> p) {
    EXPECT_GE(p, 0.0) << t;
    EXPECT_LE(p, 1.0) << t;
    ++n;
  }
  EXPECT_EQ(n, 19);
}

// Row 16: a recording is bounded (sim/recorder.h kMaxRecordDays).
TEST(BoundedInputCli, RecordingDaysAreBounded) {
  TempDir dir;
  const auto out = dir / "p.rawlog";
  const std::string world = ShellQuote((SourceDir() / "ini/worlds/office.ini").string());
  for (const std::string days : {"1000000", "0", "-3"}) {
    const auto r = Evermap("sim record --world " + world + " --scenario patrol --start 2026-11-03T00:00 --days " +
                           days + " -o " + ShellQuote(out.string()));
    EXPECT_EQ(r.exit_code, 2) << days << ": " << r.err;
    EXPECT_NE(r.err.find("--days " + days + ": expected 1..400"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace evermap::testing
