// Opening the files evermap reads: the one place that tells a user what is
// wrong with an input path, whatever the reader (rawlogs, INI files, text
// timelines, --times files, model and map files).
//
// OpenInputFile() checks what the path is before it opens it and reports,
// naming the path and what the reader expected:
//   "<path>: no such file, expected <expected>"
//   "<path>: is a directory, expected <expected>"
//   "<path>: is a FIFO, expected <expected> (a regular file)"   (and "a
//        character device", "a block device", "a socket"), unless the reader
//        accepts streams
//   "<path>: cannot be opened for reading (Permission denied), expected <expected>"
//   "<path>: is empty (0 bytes), expected <expected>"            (DataError,
//        unless the reader accepts empty files)
// All but the last are IoError. Readers that parse as they read (bounded:
// text_lines.h, atomic_file.h ReadFileBytes) accept streams, so /dev/stdin,
// a pipe or a device can be read up to their budget; readers that need to
// read a file more than once (rawlogs are scanned, then decoded) do not.
// A FIFO that is refused is never opened, so the check does not block.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace evermap {

struct InputRequest {
  // What the reader expects, for the messages: "a rawlog file", "an INI
  // configuration file", "a timeline text file".
  std::string_view expected = "a file";
  bool streams_allowed = false;  // devices, FIFOs and sockets may be read
  bool empty_allowed = true;     // a 0-byte regular file is not an error
};

// An input file opened for reading (O_RDONLY | O_CLOEXEC); closes it.
class InputFile {
 public:
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&&) = delete;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  int fd() const { return fd_; }
  bool regular() const { return regular_; }
  // Size of a regular file when it was opened (0 for streams).
  uint64_t size() const { return size_; }
  // Gives up ownership of the descriptor (the caller closes it).
  int Release();

 private:
  friend InputFile OpenInputFile(const std::string& path, const InputRequest& request);
  InputFile(int fd, bool regular, uint64_t size) : fd_(fd), regular_(regular), size_(size) {}
  int fd_ = -1;
  bool regular_ = false;
  uint64_t size_ = 0;
};

// Opens `path` after the checks above (symlinks are followed).
InputFile OpenInputFile(const std::string& path, const InputRequest& request);

}  // namespace evermap
