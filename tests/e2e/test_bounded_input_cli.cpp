// Bounded, finite, non-empty input through the spectral commands (issue 18
// rows 7, 9, 10, 11, 13, 14, 15, 16), poses inside the simulated world (row
// 8), input paths that are not what the option expects (row 17), and echoed
// text and text readers under a budget (row 18, item 3): each case is
// refused with a message naming the file/line or the option, exit 1 (data)
// or 2 (usage), and no output is written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Door(const std::string& name) {
  return ShellQuote((SourceDir() / "tests/data/door-1hz" / name).string());
}

// A uniform model of the door's day 8 in `dir`, its path shell-quoted ("" if
// fitting failed).
std::string FitDoorModel(const TempDir& dir) {
  const std::string model = ShellQuote((dir / "door.fre").string());
  const auto r = Evermap("spectral fit --input " + Door("day8.txt") + " --sample-period 1 --kind uniform --order 2 -o " +
                         model);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? model : std::string();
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
  const std::string model = FitDoorModel(dir);
  ASSERT_FALSE(model.empty());
  CommandResult r;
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

// Row 8: a pose far outside the world is refused before Embree sees it.
TEST(BoundedInputCli, RenderPosesMustLieInTheWorld) {
  TempDir dir;
  const auto out = dir / "p.png";
  const std::string world = ShellQuote((SourceDir() / "ini/worlds/office.ini").string());
  const std::string render = "sim render --world " + world + " --at 2026-11-03T10:00 -o " + ShellQuote(out.string());
  for (const std::string pose : {"1e20,4.5,0", "-5000,4.5,0", "5,1e300,0"}) {
    const auto r = Evermap(render + " --pose " + pose);
    EXPECT_EQ(r.exit_code, 1) << pose << ": " << r.err;
    EXPECT_NE(r.err.find("--pose " + pose + ": position"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is outside the region the simulator renders: x in ["), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(the world's bounding box plus 1000 m)"), std::string::npos) << r.err;
  }
  // Parse-level problems stay usage errors.
  for (const std::string pose : {"5,6,1e300", "5,6,400", "nan,6,0", "5,inf,0"}) {
    const auto r = Evermap(render + " --pose " + pose);
    EXPECT_EQ(r.exit_code, 2) << pose << ": " << r.err;
    EXPECT_NE(r.err.find("--pose \"" + pose + "\": expected"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Row 17: an input path that is not what the option reads is named as such,
// whichever command and reader.
TEST(BoundedInputCli, InputPathsSayWhatIsWrongWithThem) {
  TempDir dir;
  std::filesystem::create_directory(dir / "somedir");
  std::ofstream(dir / "empty.rawlog").flush();
  const std::string fifo = (dir / "pipe.rawlog").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string somedir = (dir / "somedir").string() + "/";
  const std::string out = " -o " + ShellQuote((dir / "m.evmap").string());
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"map build --rawlog " + ShellQuote(somedir) + out, somedir + ": is a directory, expected a rawlog file"},
      {"map build --rawlog " + ShellQuote((dir / "none.rawlog").string()) + out,
       (dir / "none.rawlog").string() + ": no such file, expected a rawlog file"},
      {"map build --rawlog " + ShellQuote(fifo) + out, fifo + ": is a FIFO, expected a rawlog file (a regular file)"},
      {"map build --rawlog " + ShellQuote((dir / "empty.rawlog").string()) + out,
       (dir / "empty.rawlog").string() + ": the file is empty (0 bytes), not a rawlog"},
      {"rawlog info /dev/null", "/dev/null: is a character device, expected a rawlog file"},
      {"rawlog info " + ShellQuote(somedir), somedir + ": is a directory, expected a rawlog file"},
      {"map build --rawlog " + ShellQuote(fifo) + " --ini " + ShellQuote(somedir) + out,
       somedir + ": is a directory, expected an INI configuration file"},
      {"map build --rawlog " + ShellQuote(fifo) + " --ini " + ShellQuote((dir / "none.ini").string()) + out,
       (dir / "none.ini").string() + ": no such file, expected an INI configuration file"},
      {"map info --map " + ShellQuote(somedir), (dir / "somedir").string() +
                                                    ": has no manifest.json, expected a map bundle directory"},
      {"spectral fit --kind nonuniform --input " + ShellQuote(somedir) + out,
       somedir + ": is a directory, expected a timeline text file"},
      {"spectral info --model " + ShellQuote(somedir), somedir + ": is a directory, expected an evermap binary file"},
  };
  for (const Case& c : cases) {
    const auto r = Evermap(c.args);
    EXPECT_EQ(r.exit_code, 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find("decoder"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "m.evmap"));
}

// Row 18 (a) and item 3: INI files are read under a line and size budget,
// and keys echoed in messages are cut.
TEST(BoundedInputCli, IniTextIsBoundedAndEchoedCut) {
  TempDir dir;
  const auto rawlog = ShellQuote((SourceDir() / "rawlogs/teach.rawlog").string());
  const auto out = " -o " + ShellQuote((dir / "m.evmap").string());
  const auto ini = dir / "big.ini";
  std::mt19937 rng(18);  // a 10 MB key of random letters
  std::string key(10 << 20, 'k');
  for (char& c : key) c = static_cast<char>('a' + rng() % 26);
  std::ofstream(ini) << "[map_teach]\n" << key << " = 1\n";
  auto r = EvermapWithoutLeakCheck("map build --rawlog " + rawlog + " --ini " + ShellQuote(ini.string()) + out);
  EXPECT_EQ(r.exit_code, 1) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find(ini.string() + ":2: a line longer than 4096 bytes; expected"), std::string::npos)
      << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 1000u);

  // A key within the line budget but long: named, cut to 80 bytes.
  std::ofstream(ini) << "[map_teach]\n" << key.substr(0, 4000) << " = 1\n";
  r = EvermapWithoutLeakCheck("map build --rawlog " + rawlog + " --ini " + ShellQuote(ini.string()) + out);
  EXPECT_EQ(r.exit_code, 1) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find(key.substr(0, 80) + "\u2026 (4000 bytes)"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_EQ(r.err.find(key.substr(0, 81)), std::string::npos);
  EXPECT_LT(r.err.size(), 1000u);

  // More than 16 MiB of short lines.
  {
    std::ofstream big(ini);
    big << "[map_teach]\n";
    const std::string comment = "# " + std::string(1000, 'c') + "\n";
    for (int i = 0; i < 17 * 1024; ++i) big << comment;
  }
  r = EvermapWithoutLeakCheck("map build --rawlog " + rawlog + " --ini " + ShellQuote(ini.string()) + out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(ini.string() + ": more than 16777216 bytes, the most an INI file may hold"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.evmap"));
}

// Item 3: `spectral predict --times` reads its file under the same budget.
TEST(BoundedInputCli, QueryTimesAreBounded) {
  TempDir dir;
  const std::string model = FitDoorModel(dir);
  ASSERT_FALSE(model.empty());
  CommandResult r;
  const auto times = dir / "times.txt";
  std::ofstream(times) << "0\n10\n" << std::string(5000, '1') << "\n";
  r = Evermap("spectral predict --model " + model + " --times " + ShellQuote(times.string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(times.string() + ":3: a line longer than 4096 bytes; expected one finite time"),
            std::string::npos)
      << r.err;
  r = Evermap("spectral predict --model " + model + " --times /dev/zero");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/dev/zero:1: a line longer than 4096 bytes"), std::string::npos) << r.err;
  std::ofstream(times) << "# only a comment\n";
  r = Evermap("spectral predict --model " + model + " --times " + ShellQuote(times.string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(times.string() + ": no times"), std::string::npos) << r.err;
  std::ofstream(times) << "5\n" << std::string(200, 'x') << "\n";
  r = Evermap("spectral predict --model " + model + " --times " + ShellQuote(times.string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(":2: \"" + std::string(80, 'x') + "\u2026 (200 bytes)\": expected one finite time"),
            std::string::npos)
      << r.err;
  r = Evermap("spectral predict --model " + model + " --times " + ShellQuote((dir / "none.txt").string()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("none.txt: no such file, expected a text file of times"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace evermap::testing
