// Writing rawlogs in MRPT's plain-observation format (a sequence of
// serialised CObservation objects), readable by rawlog-edit, RawLogViewer and
// CRawlog::loadFromRawLogFile.
//
// The file appears only when Commit() succeeds: entries go to a temporary
// file beside the target (core/atomic_file.h), so an interrupted recording
// never leaves a half-written rawlog under the requested name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace mrpt::serialization {
class CSerializable;
}

namespace evermap::io {

class RawlogWriter {
 public:
  // IoError naming `path` if its directory is missing or not writable.
  explicit RawlogWriter(std::string path);
  ~RawlogWriter();
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  // Appends one serialised object (normally an observation). IoError on a
  // write failure (e.g. disk full).
  void Write(const mrpt::serialization::CSerializable& object);
  // Flushes and renames the file into place (see AtomicFileWriter::Commit).
  void Commit();

  const std::string& path() const;
  uint64_t entries() const { return entries_; }
  uint64_t bytes_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  uint64_t entries_ = 0;
};

}  // namespace evermap::io
