#include "evermap/io/rawlog_scan.h"

#include <signal.h>

#include <cstdio>
#include <cstring>
#include <mutex>

#include "byte_source.h"
#include "entry_codec.h"
#include "entry_decoder.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"
#include "sandbox.h"

namespace evermap::io {
namespace {

std::string SignalName(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    case SIGKILL: return "SIGKILL";
    default: return "signal " + std::to_string(sig);
  }
}

// The outcome when the decoder process ended without reporting one.
ScanOutcome FromAbnormalExit(const std::string& path, const SandboxExit& exit,
                             const RawlogScanOptions& options, uint64_t entries,
                             uint64_t next_offset) {
  ScanOutcome o;
  o.status = ScanStatus::kCorrupt;
  o.entries = entries;
  o.error_entry = entries;
  o.error_offset = next_offset;
  o.stream_bytes = next_offset;
  std::string why;
  switch (exit.kind) {
    case SandboxExit::Kind::kSignaled:
      why = exit.signal == SIGKILL
                ? "decoding it was killed (out of memory: a size field is implausibly large)"
                : "decoding it crashed MRPT's deserialiser (" + SignalName(exit.signal) + ")";
      break;
    case SandboxExit::Kind::kStalled:
      why = "decoding it made no progress for " + std::to_string(options.stall_timeout_s) +
            " s (stall_timeout_s) and was stopped";
      break;
    case SandboxExit::Kind::kExited:
      if (exit.exit_code == kSandboxSanitizerReport) {
        if (!ReportIsInForeignCode(exit.child_stderr)) {
          std::fputs(exit.child_stderr.c_str(), stderr);
          throw std::logic_error("the rawlog decoder process reported a sanitizer error");
        }
        why = "decoding it crashed MRPT's deserialiser (caught by AddressSanitizer)";
        break;
      }
      why = "the decoder process failed (exit code " + std::to_string(exit.exit_code) + ")";
      break;
  }
  o.message = path + ": entry " + std::to_string(entries) + " at byte offset " +
              std::to_string(next_offset) + " is corrupt: " + why;
  return o;
}

}  // namespace

namespace {
const config::OptionTable<RawlogScanOptions>& ScanTable() {
  using O = RawlogScanOptions;
  static const config::OptionTable<O> table = {
      config::Integer("decoder_memory_mb", &O::decoder_memory_mb, config::Range::Between(64, 1 << 20)),
      config::Number("stall_timeout_s", &O::stall_timeout_s, config::Range::Between(1, 86400)),
  };
  return table;
}
}  // namespace

RawlogScanOptions RawlogScanOptions::FromConfig(const config::IniSection& s) {
  return config::ReadOptions(s, ScanTable());
}

std::optional<std::string> RawlogScanOptions::Validate() const {
  return config::ValidateOptions(*this, ScanTable()).Error();
}

ScanOutcome ScanRawlog(const std::string& path, const RawlogScanOptions& options,
                       const std::function<void(const EntryInfo&)>& on_entry) {
  // Opening in the parent first turns a missing/unreadable file into a
  // plain IoError instead of a decoder failure.
  uint64_t file_bytes = 0;
  bool compressed = false;
  {
    ByteSource probe(path);
    file_bytes = probe.file_size();
    compressed = probe.compressed();
  }

  SandboxLimits limits;
  limits.extra_address_space_bytes = options.decoder_memory_mb << 20;
  limits.stall_timeout_s = options.stall_timeout_s;

  // Registering MRPT's classes costs tens of milliseconds: do it once, in
  // the parent, so every decoder process inherits the registry.
  static std::once_flag registered;
  std::call_once(registered, RegisterRawlogClasses);

  std::optional<ScanOutcome> reported;
  uint64_t entries = 0;
  uint64_t next_offset = 0;
  const SandboxExit exit = RunSandboxed(
      limits,
      [&path](MessageSink& sink) {
        ByteSource source(path);
        const ScanOutcome outcome = DecodeEntries(source, path, [&](const EntryInfo& entry) {
          if (!sink.Send(EncodeEntry(entry))) throw IoError("parent went away");
        });
        sink.Send(EncodeOutcome(outcome));
      },
      [&](std::span<const uint8_t> message) {
        if (TypeOf(message) == MessageType::kEntry) {
          const EntryInfo entry = DecodeEntry(message);
          entries = entry.index + 1;
          next_offset = entry.end_offset;
          on_entry(entry);
        } else {
          reported = DecodeOutcome(message);
        }
      });
  if (reported && exit.kind == SandboxExit::Kind::kExited && exit.exit_code == 0) {
    return *reported;
  }
  ScanOutcome outcome = FromAbnormalExit(path, exit, options, entries, next_offset);
  outcome.file_bytes = file_bytes;
  outcome.compressed = compressed;
  return outcome;
}

}  // namespace evermap::io
