// libFuzzer target: arbitrary bytes as a rawlog file through the sandboxed
// decoder. Each input forks a decoder process, so expect ~100 execs/s; the
// point is that the parent never crashes, hangs or leaks whatever MRPT does
// with the bytes, and that every failure comes back as a clear outcome.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "evermap/io/rawlog_scan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/evermap-fuzz-rawlog-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  evermap::io::RawlogScanOptions options;
  options.decoder_memory_mb = 64;
  options.stall_timeout_s = 10;
  uint64_t entries = 0;
  const auto outcome =
      evermap::io::ScanRawlog(path, options, [&](const evermap::io::EntryInfo&) { ++entries; });
  if (outcome.entries != entries) __builtin_trap();
  if (outcome.status != evermap::io::ScanStatus::kClean && outcome.message.empty()) __builtin_trap();
  return 0;
}
