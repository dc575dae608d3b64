// Sequential bytes of a rawlog file, plain or gzip-compressed, with exact
// positions and a clear distinction between a clean end, a truncated gzip
// stream and a corrupt one (zlib data/CRC errors).
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace evermap::io {

class ByteSource {
 public:
  // Opens `path`; detects gzip by its magic bytes. Throws IoError.
  explicit ByteSource(const std::string& path);
  ~ByteSource();
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  bool compressed() const { return compressed_; }
  uint64_t file_size() const { return file_size_; }
  // Bytes delivered so far (offset in the uncompressed stream).
  uint64_t position() const { return position_; }
  // Compressed bytes consumed so far (== position() for plain files).
  uint64_t file_position() const;

  // Copies up to `count` bytes; fewer only at the end of the data. Throws
  // DataError when the gzip stream is corrupt (naming the compressed offset).
  size_t Read(void* out, size_t count);
  // True when no byte is left (may read ahead to find out).
  bool AtEnd();
  // After AtEnd(): true when the data ended inside a gzip member (the file
  // was cut short) rather than after a complete one.
  bool gzip_truncated() const { return gzip_truncated_; }
  // Non-empty once a read failed on corrupt gzip data: the DataError text
  // (MRPT's deserialisers may rethrow it under another type).
  const std::string& corruption() const { return corruption_; }

 private:
  bool Fill();  // refills the output buffer; false at the end of data

  std::string path_;
  std::FILE* file_ = nullptr;
  bool compressed_ = false;
  uint64_t file_size_ = 0;
  uint64_t position_ = 0;
  uint64_t compressed_read_ = 0;  // bytes fread from the file
  bool input_eof_ = false;
  bool stream_open_ = false;      // inside a gzip member
  bool gzip_truncated_ = false;
  std::string corruption_;
  z_stream zs_{};
  std::vector<unsigned char> in_;
  std::vector<unsigned char> out_;
  size_t out_begin_ = 0;
  size_t out_end_ = 0;
};

}  // namespace evermap::io
