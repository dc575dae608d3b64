#include "byte_source.h"

#include <cerrno>
#include <cstring>

#include "evermap/core/error.h"
#include "evermap/core/input_file.h"

namespace evermap::io {
namespace {
constexpr size_t kChunk = 1 << 18;
}

ByteSource::ByteSource(const std::string& path) : path_(path), in_(kChunk), out_(kChunk) {
  // A rawlog is read more than once (scanned, then decoded): only a regular
  // file will do; a directory, a FIFO or a device is named as such here
  // rather than failing later inside the decoder process.
  InputFile input = OpenInputFile(path, {.expected = "a rawlog file", .streams_allowed = false});
  file_ = ::fdopen(input.fd(), "rb");
  if (file_ == nullptr) throw IoError(ErrnoMessage("cannot open rawlog " + path, errno));
  input.Release();  // owned by file_ now
  if (std::fseek(file_, 0, SEEK_END) == 0) {
    const long size = std::ftell(file_);
    file_size_ = size > 0 ? static_cast<uint64_t>(size) : 0;
  }
  std::rewind(file_);
  unsigned char magic[2] = {0, 0};
  const size_t n = std::fread(magic, 1, 2, file_);
  compressed_ = n == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  std::rewind(file_);
  if (compressed_) {
    // 16 + MAX_WBITS: gzip wrapper only, so a zlib-wrapped file is refused.
    if (inflateInit2(&zs_, 16 + MAX_WBITS) != Z_OK) {
      std::fclose(file_);
      throw IoError("zlib could not initialise for " + path);
    }
  }
}

ByteSource::~ByteSource() {
  if (compressed_) inflateEnd(&zs_);
  if (file_ != nullptr) std::fclose(file_);
}

uint64_t ByteSource::file_position() const {
  return compressed_ ? compressed_read_ - zs_.avail_in : position_;
}

bool ByteSource::Fill() {
  out_begin_ = out_end_ = 0;
  if (!compressed_) {
    const size_t n = std::fread(out_.data(), 1, out_.size(), file_);
    if (n == 0 && std::ferror(file_)) throw IoError(ErrnoMessage("error reading " + path_, errno));
    out_end_ = n;
    return n > 0;
  }
  while (out_end_ == 0) {
    if (zs_.avail_in == 0 && !input_eof_) {
      const size_t n = std::fread(in_.data(), 1, in_.size(), file_);
      if (n == 0 && std::ferror(file_)) throw IoError(ErrnoMessage("error reading " + path_, errno));
      if (n == 0) input_eof_ = true;
      compressed_read_ += n;
      zs_.next_in = in_.data();
      zs_.avail_in = static_cast<uInt>(n);
    }
    if (zs_.avail_in == 0 && input_eof_) {
      gzip_truncated_ = stream_open_;
      return false;
    }
    if (!stream_open_) {
      // A new gzip member starts (files may concatenate several).
      if (inflateReset(&zs_) != Z_OK) throw IoError("zlib reset failed for " + path_);
      stream_open_ = true;
    }
    zs_.next_out = out_.data();
    zs_.avail_out = static_cast<uInt>(out_.size());
    const int rc = inflate(&zs_, Z_NO_FLUSH);
    out_end_ = out_.size() - zs_.avail_out;
    if (rc == Z_STREAM_END) {
      stream_open_ = false;
    } else if (rc == Z_DATA_ERROR || rc == Z_NEED_DICT || rc == Z_MEM_ERROR) {
      corruption_ = "corrupt gzip data near compressed byte offset " +
                    std::to_string(file_position()) + " (zlib: " +
                    (zs_.msg != nullptr ? zs_.msg : "error") + ")";
      throw DataError(path_ + ": " + corruption_);
    } else if (rc == Z_BUF_ERROR && zs_.avail_in != 0) {
      corruption_ = "gzip stream stalled at compressed byte offset " +
                    std::to_string(file_position());
      throw DataError(path_ + ": " + corruption_);
    }
  }
  return true;
}

size_t ByteSource::Read(void* out, size_t count) {
  auto* dst = static_cast<unsigned char*>(out);
  size_t done = 0;
  while (done < count) {
    if (out_begin_ == out_end_ && !Fill()) break;
    const size_t n = std::min(count - done, out_end_ - out_begin_);
    std::memcpy(dst + done, out_.data() + out_begin_, n);
    out_begin_ += n;
    done += n;
  }
  position_ += done;
  return done;
}

bool ByteSource::AtEnd() { return out_begin_ == out_end_ && !Fill(); }

}  // namespace evermap::io
