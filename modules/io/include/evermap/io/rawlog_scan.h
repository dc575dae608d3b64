// Robust, complete decoding of MRPT rawlogs.
//
// MRPT's own loader (CRawlog::loadFromRawLogFile) reports success on a
// truncated file and its deserialisers trust size fields, so a corrupted
// rawlog can make it allocate terabytes or crash. ScanRawlog() therefore
// decodes every entry with MRPT in a child process that has a bounded
// address space and no core dumps, and streams a summary of each decoded
// entry back through a pipe. The parent tells apart:
//   - a clean end of file (the last entry ended exactly at the end),
//   - a truncated file (the data ends inside an entry or a gzip member),
//   - a corrupt entry (MRPT rejected it, a size field was implausible, the
//     decoder crashed or stalled, or the object is not a rawlog entry),
// always naming the entry index and its byte offset. Nothing here ever
// crashes or hangs the calling process.
//
// Both rawlog formats are handled: action/sensory-frame pairs
// (CActionCollection + CSensoryFrame) and plain observations (CObservation*),
// gzip-compressed or not. Offsets are in the uncompressed byte stream.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "evermap/core/time.h"

namespace evermap::config {
class IniSection;
}

namespace evermap::io {

// What a decoded observation or action looks like, without MRPT types.
struct ItemInfo {
  std::string class_name;    // e.g. "CObservation2DRangeScan", "CActionRobotMovement2D"
  std::string sensor_label;  // empty for actions
  Ticks stamp = 0;           // 0 when the item carries no valid timestamp
  // Sizes where the class has them (0 = not applicable):
  uint32_t image_width = 0;   // camera image, or 3D range image
  uint32_t image_height = 0;
  uint32_t scan_size = 0;     // rays of a 2D scan, beams of a range sensor,
                              // points of a cloud or 3D scan
  bool image_external = false;  // image stored in an external file
};

enum class EntryKind : uint8_t { kObservation = 0, kSensoryFrame = 1, kActionCollection = 2 };

// One top-level rawlog entry.
struct EntryInfo {
  EntryKind kind = EntryKind::kObservation;
  uint64_t index = 0;
  uint64_t begin_offset = 0;  // first byte of the entry
  uint64_t end_offset = 0;    // one past its last byte
  std::string class_name;     // CSensoryFrame, CActionCollection or a CObservation*
                              // (MRPT class names without their namespace)
  // Observations of a sensory frame, actions of an action collection, or
  // the observation itself for plain-observation rawlogs.
  std::vector<ItemInfo> items;
};

enum class ScanStatus {
  kClean,      // every entry decoded; the file ends after the last one
  kTruncated,  // the file ends inside an entry (or is empty)
  kCorrupt,    // an entry could not be decoded
};

// How a scan ended.
struct ScanOutcome {
  ScanStatus status = ScanStatus::kClean;
  uint64_t entries = 0;         // entries decoded successfully
  uint64_t error_entry = 0;     // index of the failing entry (not clean)
  uint64_t error_offset = 0;    // its byte offset (not clean)
  uint64_t stream_bytes = 0;    // uncompressed bytes decoded
  uint64_t file_bytes = 0;      // size of the file on disk
  bool compressed = false;
  std::string message;          // complete, user-facing description
};

// Options of the rawlog decoder ([rawlog_reader] in ini/rawlog.ini).
struct RawlogScanOptions {
  // Address-space budget of the decoder process beyond what it inherits.
  // A size field that would need more is reported as corrupt.
  uint64_t decoder_memory_mb = 4096;
  // The decoder is stopped and the entry reported as corrupt when it makes no
  // progress for this long (a hostile size field can make MRPT loop).
  double stall_timeout_s = 120.0;

  static RawlogScanOptions FromConfig(const config::IniSection& section);
  std::optional<std::string> Validate() const;
};

// Decodes every entry of `path`, calling `on_entry` in order for each entry
// that decoded successfully, and returns how the scan ended. Throws IoError
// if the file cannot be opened at all.
ScanOutcome ScanRawlog(const std::string& path, const RawlogScanOptions& options,
                       const std::function<void(const EntryInfo&)>& on_entry);

}  // namespace evermap::io
