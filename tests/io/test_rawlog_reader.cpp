// ReadObservations: every observation of a clean rawlog, in order, in both
// rawlog formats; a damaged file is refused before anything is delivered.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationImage.h>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_reader.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::SourceDir;

std::map<std::string, int> CountClasses(const std::string& path, uint64_t* delivered = nullptr) {
  std::map<std::string, int> counts;
  uint64_t last_entry = 0;
  const uint64_t n = ReadObservations(path, RawlogScanOptions{}, [&](uint64_t entry, const auto& obs) {
    EXPECT_GE(entry, last_entry);  // file order
    last_entry = entry;
    ++counts[obs->GetRuntimeClass()->className];
  });
  if (delivered != nullptr) *delivered = n;
  return counts;
}

TEST(RawlogReader, PlainObservationsOfASimulatedRun) {
  uint64_t n = 0;
  const auto counts = CountClasses((SourceDir() / "rawlogs/teach.rawlog").string(), &n);
  EXPECT_EQ(counts.at("mrpt::obs::CObservationImage"), 68);
  EXPECT_GT(counts.at("mrpt::obs::CObservationOdometry"), 68);
  int total = 0;
  for (const auto& [name, c] : counts) total += c;
  EXPECT_EQ(static_cast<uint64_t>(total), n);
}

TEST(RawlogReader, SensoryFramesOfARealRobotSkippingActions) {
  // 224 action/sensory-frame pairs + one frame: 225 laser scans, no actions.
  const auto counts = CountClasses((SourceDir() / "rawlogs/telecom_faculty_loop.rawlog").string());
  ASSERT_EQ(counts.size(), 1u);
  EXPECT_EQ(counts.at("mrpt::obs::CObservation2DRangeScan"), 225);
}

TEST(RawlogReader, ATruncatedFileIsRefusedBeforeAnyObservation) {
  evermap::testing::TempDir dir;
  auto bytes = evermap::testing::ReadBytes(SourceDir() / "rawlogs/teach.rawlog");
  bytes.resize(bytes.size() / 2);
  const auto cut = dir / "cut.rawlog";
  evermap::testing::WriteBytes(cut, bytes);
  int calls = 0;
  try {
    ReadObservations(cut.string(), RawlogScanOptions{}, [&](uint64_t, const auto&) { ++calls; });
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.rawlog"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(ReadObservations((dir / "missing.rawlog").string(), RawlogScanOptions{},
                                [](uint64_t, const auto&) {}),
               IoError);
}

// Issue 18 row 17: a path that is not a rawlog file is named as such before
// any decoder process runs (it used to read "entry 0 ... is corrupt: the
// decoder process failed (exit code 70)").
TEST(RawlogReader, PathsThatAreNotRawlogFilesAreNamed) {
  evermap::testing::TempDir dir;
  const std::string somedir = (dir / "somedir").string();
  std::filesystem::create_directory(somedir);
  const std::string fifo = (dir / "pipe.rawlog").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {somedir + "/", somedir + "/: is a directory, expected a rawlog file"},
      {fifo, fifo + ": is a FIFO, expected a rawlog file (a regular file)"},
      {"/dev/zero", "/dev/zero: is a character device, expected a rawlog file (a regular file)"},
      {(dir / "none.rawlog").string(), (dir / "none.rawlog").string() + ": no such file, expected a rawlog file"},
  };
  for (const auto& [path, message] : cases) {
    for (const bool scan_only : {true, false}) {
      try {
        if (scan_only) {
          ScanRawlog(path, RawlogScanOptions{}, [](const EntryInfo&) {});
        } else {
          ReadObservations(path, RawlogScanOptions{}, [](uint64_t, const auto&) {});
        }
        ADD_FAILURE() << path << ": no error";
      } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), message);
      }
    }
  }
}

}  // namespace
}  // namespace evermap::io
