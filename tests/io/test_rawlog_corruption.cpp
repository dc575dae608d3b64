// The rawlog decoder against a corruption corpus made from real rawlogs:
// truncations, an empty file, seeded byte flips and huge size fields. Every
// case must end in a clear outcome (clean, truncated or corrupt with the
// entry and offset named) without crashing or hanging this process.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "evermap/io/rawlog_scan.h"
#include "test_files.h"

namespace evermap::io {
namespace {

using evermap::testing::kMrptDatasets;
using evermap::testing::ReadBytes;
using evermap::testing::ReadUncompressed;
using evermap::testing::TempDir;
using evermap::testing::WriteBytes;
using evermap::testing::WriteGzip;

struct Scan {
  ScanOutcome outcome;
  std::vector<EntryInfo> entries;
};

Scan ScanFile(const std::filesystem::path& path) {
  // These rawlogs are small: a tight memory budget makes a hostile size
  // field fail fast instead of zero-filling gigabytes first.
  RawlogScanOptions options;
  options.decoder_memory_mb = 64;
  Scan scan;
  scan.outcome = ScanRawlog(path.string(), options,
                            [&](const EntryInfo& e) { scan.entries.push_back(e); });
  return scan;
}

// The message of every failed scan names the file, the entry and its offset.
void ExpectClearFailure(const Scan& scan, const std::filesystem::path& path) {
  const ScanOutcome& o = scan.outcome;
  ASSERT_NE(o.status, ScanStatus::kClean);
  EXPECT_EQ(o.entries, scan.entries.size());
  EXPECT_EQ(o.error_entry, o.entries);
  EXPECT_NE(o.message.find(path.string()), std::string::npos) << o.message;
  if (o.entries > 0 || o.error_offset > 0) {
    EXPECT_NE(o.message.find("entry " + std::to_string(o.error_entry) + " at byte offset " +
                             std::to_string(o.error_offset)),
              std::string::npos)
        << o.message;
  }
}

class RawlogCorruption : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    source_ = kMrptDatasets / GetParam();
    ASSERT_TRUE(std::filesystem::exists(source_)) << source_ << " (install mrpt-common)";
    plain_ = ReadUncompressed(source_);
    plain_path_ = dir_ / "plain.rawlog";
    WriteBytes(plain_path_, plain_);
    // Every dataset is tried both plain and gzip-compressed.
    const auto gz_path = dir_ / "source.rawlog.gz";
    WriteGzip(gz_path, plain_);
    compressed_ = ReadBytes(gz_path);
    reference_ = ScanFile(plain_path_);
    ASSERT_EQ(reference_.outcome.status, ScanStatus::kClean) << reference_.outcome.message;
    ASSERT_GT(reference_.entries.size(), 0u);
  }

  // Index of the entry containing byte `offset` of the plain stream.
  size_t EntryAt(uint64_t offset) const {
    for (const EntryInfo& e : reference_.entries) {
      if (offset < e.end_offset) return e.index;
    }
    return reference_.entries.size();
  }

  TempDir dir_;
  std::filesystem::path source_;
  std::filesystem::path plain_path_;
  std::vector<uint8_t> compressed_;
  std::vector<uint8_t> plain_;
  Scan reference_;
};

TEST_P(RawlogCorruption, PlainTruncationNamesTheEntryThatWasCut) {
  for (int percent : {10, 50, 99}) {
    const uint64_t cut = plain_.size() * percent / 100;
    const auto path = dir_ / ("cut" + std::to_string(percent) + ".rawlog");
    WriteBytes(path, std::vector<uint8_t>(plain_.begin(), plain_.begin() + cut));
    const Scan scan = ScanFile(path);
    const size_t entry = EntryAt(cut);
    const bool on_boundary = entry < reference_.entries.size() &&
                             reference_.entries[entry].begin_offset == cut;
    if (on_boundary) {
      EXPECT_EQ(scan.outcome.status, ScanStatus::kClean);
      EXPECT_EQ(scan.outcome.entries, entry);
      continue;
    }
    SCOPED_TRACE(scan.outcome.message);
    EXPECT_EQ(scan.outcome.status, ScanStatus::kTruncated);
    EXPECT_EQ(scan.outcome.error_entry, entry);
    EXPECT_EQ(scan.outcome.error_offset, reference_.entries[entry].begin_offset);
    EXPECT_NE(scan.outcome.message.find("truncated"), std::string::npos);
    ExpectClearFailure(scan, path);
  }
}

TEST_P(RawlogCorruption, CompressedTruncationIsReportedAsTruncated) {
  for (int percent : {0, 10, 50, 99}) {
    const uint64_t cut = compressed_.size() * percent / 100;
    const auto path = dir_ / ("gzcut" + std::to_string(percent) + ".rawlog");
    WriteBytes(path, std::vector<uint8_t>(compressed_.begin(), compressed_.begin() + cut));
    const Scan scan = ScanFile(path);
    SCOPED_TRACE(scan.outcome.message);
    EXPECT_EQ(scan.outcome.status, ScanStatus::kTruncated);
    EXPECT_LT(scan.entries.size(), reference_.entries.size());
    ExpectClearFailure(scan, path);
    if (percent == 0) {
      EXPECT_NE(scan.outcome.message.find("empty"), std::string::npos);
    }
  }
}

TEST_P(RawlogCorruption, SeededByteFlipsNeverCrashOrHang) {
  std::mt19937_64 rng(20261213);
  int failures = 0;
  for (bool gzip : {false, true}) {
    const std::vector<uint8_t>& original = gzip ? compressed_ : plain_;
    std::uniform_int_distribution<size_t> where(0, original.size() - 1);
    std::uniform_int_distribution<int> bit(0, 7);
    for (int i = 0; i < 100; ++i) {
      std::vector<uint8_t> bytes = original;
      const size_t at = where(rng);
      bytes[at] ^= static_cast<uint8_t>(1u << bit(rng));
      const auto path = dir_ / "flip.rawlog";
      WriteBytes(path, bytes);
      const Scan scan = ScanFile(path);
      SCOPED_TRACE((gzip ? "gzip" : "plain") + std::string(" flip at ") + std::to_string(at) +
                   ": " + scan.outcome.message);
      if (scan.outcome.status == ScanStatus::kClean) {
        // The flip sat in payload bytes the format cannot tell from data.
        EXPECT_EQ(scan.entries.size(), reference_.entries.size());
        EXPECT_FALSE(gzip) << "gzip's CRC must catch every flip";
      } else {
        ++failures;
        ExpectClearFailure(scan, path);
        if (!gzip) {
          EXPECT_LE(scan.outcome.error_offset, at);
        }
      }
    }
  }
  EXPECT_GE(failures, 100) << "at least every gzip flip is detected";
}

TEST_P(RawlogCorruption, HugeSizeFieldsAreCorruptNotFatal) {
  // The 4 bytes after every class-name header are the first field of the
  // object (often a count or a size): set them to absurd values.
  int cases = 0;
  for (size_t i = 0; i + 16 < plain_.size() && cases < 40; ++i) {
    const uint8_t len = plain_[i] & 0x7f;
    if ((plain_[i] & 0x80) == 0 || len < 6 || i + 1 + len + 5 > plain_.size()) continue;
    const std::string name(reinterpret_cast<const char*>(&plain_[i + 1]), len);
    if (name.find("CObservation") == std::string::npos &&
        name.find("CSensoryFrame") == std::string::npos) {
      continue;
    }
    for (uint32_t value : {0xFFFFFFFFu, 0x7FFFFFF0u}) {
      std::vector<uint8_t> bytes = plain_;
      std::memcpy(&bytes[i + 1 + len + 1], &value, 4);  // after the version byte
      const auto path = dir_ / "huge.rawlog";
      WriteBytes(path, bytes);
      const Scan scan = ScanFile(path);
      SCOPED_TRACE(scan.outcome.message);
      if (scan.outcome.status != ScanStatus::kClean) ExpectClearFailure(scan, path);
      ++cases;
    }
    i += len;
  }
  EXPECT_GT(cases, 0);
}

INSTANTIATE_TEST_SUITE_P(MrptDatasets, RawlogCorruption,
                         ::testing::Values("2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog",
                                           "tests_rgbd.rawlog", "RO-SLAM_demo.rawlog",
                                           "kf-slam_6D_demo.rawlog"));

}  // namespace
}  // namespace evermap::io
