// Replays the minimised fuzz findings of tests/data/rawlog-fuzz: inputs that
// crash MRPT's deserialiser must read as a corrupt entry, named with its
// index and offset, and leave this process running.
#include <gtest/gtest.h>

#include "evermap/core/error.h"
#include "evermap/io/rawlog_scan.h"
#include "evermap/io/rawlog_source.h"
#include "test_files.h"

namespace evermap::io {
namespace {

class RawlogFuzzRegression : public ::testing::TestWithParam<const char*> {};

TEST_P(RawlogFuzzRegression, ReadsAsACorruptFirstEntry) {
  const auto path = (evermap::testing::SourceDir() / "tests/data/rawlog-fuzz" / GetParam()).string();
  RawlogScanOptions options;
  options.decoder_memory_mb = 256;
  const ScanOutcome o = ScanRawlog(path, options, [](const EntryInfo&) {});
  EXPECT_EQ(o.status, ScanStatus::kCorrupt) << o.message;
  EXPECT_EQ(o.entries, 0u);
  EXPECT_EQ(o.error_entry, 0u);
  EXPECT_EQ(o.error_offset, 0u);
  EXPECT_NE(o.message.find(path + ": entry 0 at byte offset 0 is corrupt"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("crashed MRPT's deserialiser"), std::string::npos) << o.message;

  // A source over it refuses the run before delivering anything.
  RawlogSource source(path, options);
  int items = 0;
  EXPECT_THROW(source.Run([&](const SourceItem&) { ++items; }), DataError);
  EXPECT_EQ(items, 0);
}

INSTANTIATE_TEST_SUITE_P(Minimised, RawlogFuzzRegression,
                         ::testing::Values("segv-entry30.rawlog", "segv-entry38.rawlog", "segv-entry148.rawlog",
                                           "segv-entry188.rawlog"));

}  // namespace
}  // namespace evermap::io
