// The output policy end to end (core/output_policy.h, issue 18 rows 1, 3, 4,
// 5, 6 and 12): devices and FIFOs written in place, outputs equal to inputs
// refused, nothing written into a bundle by a command that does not own it,
// files a user keeps in a bundle survive updates, `map build -o` replaces only
// bundles, and write errors on stdout are errors.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli.h"

namespace evermap::testing {
namespace {

namespace fs = std::filesystem;

fs::path Shipped(const std::string& name) { return SourceDir() / "rawlogs" / name; }
std::string Q(const fs::path& p) { return ShellQuote(p.string()); }
std::string MapIni() { return Q(SourceDir() / "ini" / "map.ini"); }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// One bundle taught from the shipped teach run; tests that change a bundle
// work on a copy.
class OutputPolicyCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    map_ = *dir_ / "office.evmap";
    const auto r = EvermapWithoutLeakCheck("map build --quiet --rawlog " + Q(Shipped("teach.rawlog")) + " --ini " +
                                           MapIni() + " -o " + Q(map_));
    build_ok_ = r.exit_code == 0;
    build_err_ = r.err;
    // A small uniform model for the spectral commands.
    std::ofstream(*dir_ / "w.txt") << "0\n1\n0\n1\n1\n0\n1\n0\n";
    fit_ok_ = Evermap("spectral fit --input " + Q(*dir_ / "w.txt") + " --sample-period 1 -o " +
                      Q(*dir_ / "m.fre"))
                  .exit_code == 0;
  }
  static void TearDownTestSuite() { delete dir_; }
  void SetUp() override {
    ASSERT_TRUE(build_ok_) << build_err_;
    ASSERT_TRUE(fit_ok_);
  }
  static fs::path CopyOfMap(const TempDir& into) {
    const fs::path copy = into / "copy.evmap";
    fs::copy(map_, copy, fs::copy_options::recursive);
    return copy;
  }
  static std::string Model() { return Q(*dir_ / "m.fre"); }

  static TempDir* dir_;
  static fs::path map_;
  static bool build_ok_, fit_ok_;
  static std::string build_err_;
};
TempDir* OutputPolicyCli::dir_ = nullptr;
fs::path OutputPolicyCli::map_;
bool OutputPolicyCli::build_ok_ = false;
bool OutputPolicyCli::fit_ok_ = false;
std::string OutputPolicyCli::build_err_;

// ---- row 1: a device or FIFO output is written in place --------------------
// The devices are reached through symlinks in a temporary folder: the old
// writer replaced the link (as root it replaced /dev/null itself).
TEST_F(OutputPolicyCli, DeviceOutputIsWrittenInPlaceNeverReplaced) {
  TempDir t;
  fs::create_symlink("/dev/null", t / "null");
  const auto r = Evermap("spectral predict --model " + Model() + " --from 0 --to 10 --step 1 -o " + Q(t / "null"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(t / "null")));
  EXPECT_EQ(fs::read_symlink(t / "null"), "/dev/null");
  EXPECT_EQ(std::distance(fs::directory_iterator(t.path()), {}), 1) << "no temporary file left";
}

TEST_F(OutputPolicyCli, FullDeviceOutputFailsAndStaysADevice) {
  TempDir t;
  fs::create_symlink("/dev/full", t / "full");
  const auto r = Evermap("spectral predict --model " + Model() + " --from 0 --to 10 --step 1 -o " + Q(t / "full"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, "cannot write " + (t / "full").string() + ": No space left on device")) << r.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(t / "full")));
}

TEST_F(OutputPolicyCli, FifoOutputIsWrittenInPlace) {
  TempDir t;
  const fs::path fifo = t / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto r = RunCommand("cat " + Q(fifo) + " > " + Q(t / "got") + " & " + ShellQuote(EvermapBinary()) +
                            " spectral predict --model " + Model() + " --from 0 --to 2 --step 1 -o " + Q(fifo) +
                            "; rc=$?; wait; exit $rc");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Slurp(t / "got"), "0 0.000000\n1 1.000000\n2 0.000000\n");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

// /dev/stdout is a symlink in /dev: it is written through, never renamed over
// (stdout is a regular file here: RunCommand redirects it).
// ---- row 3: an output that is an input is refused ----------------------------
TEST_F(OutputPolicyCli, FitOntoItsInputIsRefused) {
  TempDir t;
  const fs::path w = t / "w.txt";
  fs::copy_file(*dir_ / "w.txt", w);
  const std::string before = Slurp(w);
  const auto r = Evermap("spectral fit --input " + Q(w) + " --sample-period 1 -o " + Q(w));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--output " + w.string() + " is the same file as --input " + w.string())) << r.err;
  EXPECT_EQ(Slurp(w), before);
  // The same through a hard link.
  fs::create_hard_link(w, t / "alias.txt");
  const auto linked = Evermap("spectral fit --input " + Q(w) + " --sample-period 1 -o " + Q(t / "alias.txt"));
  EXPECT_EQ(linked.exit_code, 2) << linked.err;
  EXPECT_EQ(Slurp(w), before);
}

TEST_F(OutputPolicyCli, RawlogReportOntoTheRawlogIsRefused) {
  TempDir t;
  const fs::path rawlog = t / "x.rawlog";
  fs::copy_file(Shipped("kinect_frame.rawlog"), rawlog);
  const auto r = Evermap("rawlog info " + Q(rawlog) + " -o " + Q(rawlog));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "is the same file as FILE " + rawlog.string())) << r.err;
  EXPECT_EQ(ReadBytes(rawlog), ReadBytes(Shipped("kinect_frame.rawlog")));
}

TEST_F(OutputPolicyCli, LocaliseCsvOntoTheRawlogOrTheIniIsRefused) {
  TempDir t;
  const fs::path rawlog = t / "day.rawlog";
  const fs::path ini = t / "map.ini";
  fs::copy_file(Shipped("route_day2.rawlog"), rawlog);
  fs::copy_file(SourceDir() / "ini" / "map.ini", ini);
  fs::create_symlink(rawlog, t / "link.csv");
  const std::string base = "localise --map " + Q(map_) + " --rawlog " + Q(rawlog) + " --ini " + Q(ini) + " --csv ";
  for (const fs::path& csv : {rawlog, ini, t / "link.csv"}) {
    SCOPED_TRACE(csv.string());
    const auto r = Evermap(base + Q(csv));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(Contains(r.err, "--csv " + csv.string() + " is the same file as ")) << r.err;
  }
  EXPECT_EQ(ReadBytes(rawlog), ReadBytes(Shipped("route_day2.rawlog")));
  EXPECT_EQ(ReadBytes(ini), ReadBytes(SourceDir() / "ini" / "map.ini"));
}

// ---- row 4: nothing is written into a bundle the command does not own -------
TEST_F(OutputPolicyCli, ExportIntoTheBundleIsRefused) {
  TempDir t;
  const fs::path copy = CopyOfMap(t);
  const auto manifest = ReadBytes(copy / "manifest.json");
  const auto r = Evermap("map export --map " + Q(copy) + " --format json -o " + Q(copy / "manifest.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--output " + (copy / "manifest.json").string() + " is inside the map bundle " +
                                  fs::canonical(copy).string()))
      << r.err;
  EXPECT_EQ(ReadBytes(copy / "manifest.json"), manifest);
  const auto png = Evermap("map export --map " + Q(copy) + " --format png -o " + Q(copy / "top.png"));
  EXPECT_EQ(png.exit_code, 2) << png.err;
  const auto csv = Evermap("localise --map " + Q(map_) + " --rawlog " + Q(Shipped("route_day2.rawlog")) +
                           " --csv " + Q(copy / "loc.csv"));
  EXPECT_EQ(csv.exit_code, 2) << csv.err;
  EXPECT_FALSE(fs::exists(copy / "top.png"));
  EXPECT_FALSE(fs::exists(copy / "loc.csv"));
  EXPECT_EQ(Evermap("map info --map " + Q(copy)).exit_code, 0);
}

// ---- row 5: a bundle keeps the files it does not know ------------------------
TEST_F(OutputPolicyCli, UpdateAndRebuildKeepTheUsersFiles) {
  TempDir t;
  const fs::path copy = CopyOfMap(t);
  std::ofstream(copy / "NOTES.txt") << "taught on Monday; the lab door sticks\n";
  fs::create_directory(copy / "photos");
  std::ofstream(copy / "photos" / "lab.txt") << "a photo";
  const auto u = EvermapWithoutLeakCheck("map update --quiet --map " + Q(copy) + " --rawlog " +
                                         Q(Shipped("route_day2.rawlog")) + " --ini " + MapIni());
  ASSERT_EQ(u.exit_code, 0) << u.err;
  EXPECT_TRUE(Contains(u.out, "saved ")) << u.out;
  EXPECT_EQ(Slurp(copy / "NOTES.txt"), "taught on Monday; the lab door sticks\n");
  EXPECT_EQ(Slurp(copy / "photos" / "lab.txt"), "a photo");
  const auto b = EvermapWithoutLeakCheck("map build --quiet --rawlog " + Q(Shipped("teach.rawlog")) + " --ini " +
                                         MapIni() + " -o " + Q(copy));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(Slurp(copy / "NOTES.txt"), "taught on Monday; the lab door sticks\n");
  EXPECT_EQ(Slurp(copy / "photos" / "lab.txt"), "a photo");
  EXPECT_EQ(Evermap("map info --map " + Q(copy)).exit_code, 0);
}

// ---- row 6: `map build -o DIR` replaces only a bundle or an empty folder -----
TEST_F(OutputPolicyCli, BuildRefusesAFolderThatIsNotABundle) {
  TempDir t;
  const fs::path web = t / "web";
  fs::create_directory(web);
  std::ofstream(web / "manifest.json") << "{\"name\": \"my site\"}\n";
  std::ofstream(web / "index.html") << "<html></html>\n";
  const auto r = EvermapWithoutLeakCheck("map build --rawlog " + Q(Shipped("teach.rawlog")) + " --ini " + MapIni() +
                                         " -o " + Q(web));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.err, "not an evermap map bundle (it holds index.html, manifest.json")) << r.err;
  EXPECT_TRUE(Contains(r.err, "refusing to replace it")) << r.err;
  EXPECT_EQ(Slurp(web / "index.html"), "<html></html>\n");
  EXPECT_EQ(Slurp(web / "manifest.json"), "{\"name\": \"my site\"}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(t.path()), {}), 1) << "no lock or temporary file made";
}

// ---- row 12: write errors on stdout are errors -------------------------------
TEST_F(OutputPolicyCli, FullStdoutIsAnError) {
  const auto predict = RunCommand("( " + ShellQuote(EvermapBinary()) + " spectral predict --model " + Model() +
                                  " --from 0 --to 10 --step 1 >/dev/full )");
  EXPECT_EQ(predict.exit_code, 1);
  EXPECT_TRUE(Contains(predict.err, "cannot write to standard output: No space left on device")) << predict.err;
  const auto info = RunCommand("( " + ShellQuote(EvermapBinary()) + " map info --map " + Q(map_) + " >/dev/full )");
  EXPECT_EQ(info.exit_code, 1);
  EXPECT_TRUE(Contains(info.err, "cannot write to standard output")) << info.err;
}

TEST_F(OutputPolicyCli, ClosedPipeOnStdoutIsAnError) {
  TempDir t;
  // 10^5 lines (~2 MB) cannot fit in the pipe: the writes after `head` has
  // exited fail with EPIPE (SIGPIPE is ignored).
  const auto r = RunCommand("( " + ShellQuote(EvermapBinary()) + " spectral predict --model " + Model() +
                            " --from 0 --to 100000 --step 1 2>" + Q(t / "err") + "; echo $? >" + Q(t / "rc") +
                            " ) | head -c 1 >/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Slurp(t / "rc"), "1\n");
  EXPECT_TRUE(Contains(Slurp(t / "err"), "cannot write to standard output")) << Slurp(t / "err");
}

}  // namespace
}  // namespace evermap::testing
