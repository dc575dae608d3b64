// Atomic file replacement and bounded file reading.
//
// A file written through AtomicFileWriter is either completely the old file
// or completely the new one, even after a crash or power loss: the bytes go
// to a temporary file "<path>.tmp.XXXXXX" in the same directory, and
// Commit() flushes it, fsyncs it, renames it over <path> and fsyncs the
// directory. If Commit() is never reached (an exception, an early return)
// the destructor removes the temporary file and <path> is untouched.
//
// The new file gets the permission bits of the file it replaces, or
// 0666 & ~umask (normally 0644) if there was none, like a file created by
// open(2). Renaming replaces a symlink at <path> itself, not its target.
//
// Outputs that are not regular files (output_policy.h): when <path> exists
// and is (or links to) a character or block device, a FIFO or a socket, it
// is written in place - opened O_WRONLY, never created, truncated, renamed
// over or removed - so `-o /dev/null` or `-o fifo` behave as in any Unix
// tool; write errors (e.g. ENOSPC from /dev/full) are IoErrors as usual.
// `-o /dev/stdout` (/dev/stderr, /dev/fd/N) is written in place too, also
// when it names a regular file (truncated first, like a shell's `>`). A
// directory at <path> is never replaced (Commit's rename fails: IoError).
//
// While the temporary file exists it is registered with signal_cleanup.h, so
// SIGINT/SIGTERM remove it when the process ends through those handlers.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/core/signal_cleanup.h"

namespace evermap {

class AtomicFileWriter {
 public:
  // Creates the temporary file (or opens an existing device/FIFO/socket in
  // place); IoError (naming `path` and the OS reason) if the directory does
  // not exist or is not writable.
  explicit AtomicFileWriter(std::string path);
  // Removes the temporary file unless Commit() succeeded. Never throws.
  ~AtomicFileWriter();

  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  AtomicFileWriter(AtomicFileWriter&& other) noexcept;
  AtomicFileWriter& operator=(AtomicFileWriter&& other) noexcept;

  // Appends bytes (buffered; large writes go straight to the file). IoError
  // on failure (e.g. disk full), after which only destruction is useful.
  void Write(std::span<const uint8_t> bytes);
  void Write(std::string_view bytes);

  // Flush, fsync, rename over the target, fsync the directory. IoError on
  // failure: before the rename the target keeps its old content and the
  // temporary file is removed on destruction; if only the final directory
  // sync fails, the new content is in place (committed() is true) but may
  // not survive a power loss. UsageError if called twice, after a failed
  // write, or on a moved-from writer.
  void Commit();

  const std::string& path() const { return path_; }
  // Empty when writing in place.
  const std::string& temp_path() const { return temp_path_; }
  // True when `path` is an existing device, FIFO or socket written in place.
  bool in_place() const { return in_place_; }
  uint64_t bytes_written() const { return bytes_written_; }
  bool committed() const { return committed_; }

 private:
  void Flush();
  void WriteToFd(const uint8_t* data, size_t n);
  void Discard() noexcept;

  std::string path_;
  std::string temp_path_;
  int fd_ = -1;
  bool committed_ = false;
  bool failed_ = false;
  bool in_place_ = false;
  uint64_t bytes_written_ = 0;
  TempPathGuard temp_guard_;
  std::vector<uint8_t> buffer_;
};

// Writes `bytes` to `path` atomically (AtomicFileWriter + Commit).
void WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes);
void WriteFileAtomically(const std::string& path, std::string_view bytes);

// Reads a whole file. IoError if it cannot be opened or read (named by
// OpenInputFile, input_file.h: "<path>: is a directory, expected
// <expected>"); DataError naming the file and both sizes if it holds more
// than `max_bytes` bytes (the limit is enforced while reading, so a huge or
// growing file or a pipe is never read beyond it).
std::vector<uint8_t> ReadFileBytes(const std::string& path, uint64_t max_bytes,
                                   std::string_view expected = "a file");
// The same for a file already open for reading (`fd`, not closed here;
// `path` names it in messages): several files opened together are read from
// one version even if their directory is replaced meanwhile.
std::vector<uint8_t> ReadOpenFile(int fd, const std::string& path, uint64_t max_bytes);

}  // namespace evermap
