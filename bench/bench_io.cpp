// Rawlog decoding throughput: the sandboxed scan used by every command that
// reads rawlogs, on the shipped real rawlogs.
#include <benchmark/benchmark.h>

#include <string>

#include "evermap/io/rawlog_scan.h"

namespace {

const std::string kRawlogs = EVERMAP_SOURCE_DIR "/rawlogs/";

void BM_ScanRawlog(benchmark::State& state, const std::string& file) {
  const std::string path = kRawlogs + file;
  uint64_t bytes = 0;
  for (auto _ : state) {
    uint64_t entries = 0;
    const auto outcome = evermap::io::ScanRawlog(path, {}, [&](const auto&) { ++entries; });
    if (outcome.status != evermap::io::ScanStatus::kClean) state.SkipWithError("scan failed");
    bytes += outcome.stream_bytes;
    benchmark::DoNotOptimize(entries);
  }
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
}

BENCHMARK_CAPTURE(BM_ScanRawlog, telecom_loop_449_entries, "telecom_faculty_loop.rawlog")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ScanRawlog, kinect_frame_640x480, "kinect_frame.rawlog")
    ->Unit(benchmark::kMillisecond);

}  // namespace
