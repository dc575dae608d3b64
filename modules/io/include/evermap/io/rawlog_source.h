// An MRPT rawlog file as an observation source (observation_source.h).
//
// The whole file is proven clean first (rawlog_scan.h: every entry decoded
// in a sandboxed process), so a corrupt or truncated rawlog is a DataError
// naming the file, entry and byte offset before any observation reaches a
// pipeline: a run never half-updates a map. Then the entries are decoded in
// this process, once, and streamed: plain observations, every observation of
// a sensory frame, and the actions of action collections (odometry
// increments). Both rawlog formats, gzip-compressed or not.
//
// Images stored externally (rawlog-grabber, CCameraSensor) are found as
// MRPT's readers find them (images_directory.h: <stem>_Images beside the
// rawlog), which is MRPT's image path base while Produce() runs (restored
// afterwards). They load lazily, when a pipeline needs the pixels; a missing
// or undecodable image file is then a DataError naming the rawlog, the
// entry, the observation and the image path.
#pragma once

#include <cstdint>
#include <string>

#include "evermap/io/observation_source.h"
#include "evermap/io/rawlog_scan.h"

namespace evermap::io {

class RawlogSource final : public ObservationSource {
 public:
  // `max_entries`: stream only the first top-level entries (0 = all).
  explicit RawlogSource(std::string path, RawlogScanOptions options = {}, uint64_t max_entries = 0)
      : path_(std::move(path)), options_(options), max_entries_(max_entries) {}

  std::string Name() const override { return path_; }
  const std::string& path() const { return path_; }

 protected:
  void Produce(Emitter& out) override;

 private:
  std::string path_;
  RawlogScanOptions options_;
  uint64_t max_entries_;
};

}  // namespace evermap::io
