#include "evermap/core/byte_io.h"

#include <algorithm>
#include <string>

#include "evermap/core/error.h"

namespace evermap {

namespace {

std::string Plural(uint64_t n, std::string_view unit) {
  std::string s = std::to_string(n);
  s += ' ';
  s += unit;
  if (n != 1) s += 's';
  return s;
}

}  // namespace

void ByteWriter::Grow(size_t additional) {
  // Capacity grows geometrically; the spare room (the part of the vector
  // past size_, zero-filled by resize) only extends a window ahead, so pages
  // that are never written are never touched.
  constexpr size_t kWindow = size_t{64} << 10;
  const size_t need = size_ + additional;
  if (need > buffer_.capacity()) {
    buffer_.reserve(std::max({need, 2 * buffer_.capacity(), size_t{256}}));
  }
  buffer_.resize(std::min(buffer_.capacity(), std::max(need, size_ + kWindow)));
}

void ByteWriter::PutSlow(const uint8_t* data, size_t n) {
  if (n < 4096) {
    Grow(n);
    std::memcpy(buffer_.data() + size_, data, n);
    size_ += n;
    return;
  }
  // Bulk: drop the spare room and append directly (vector::insert grows
  // geometrically and copies once, without zero-filling the new bytes first).
  buffer_.resize(size_);
  buffer_.insert(buffer_.end(), data, data + n);
  size_ = buffer_.size();
}

bool ByteReader::Bool() {
  const size_t start = offset_;
  const uint8_t b = U8();
  if (b > 1) FailAt(start, "expected a bool (0 or 1), found " + std::to_string(b));
  return b == 1;
}

uint64_t ByteReader::ReadCount(uint64_t min_bytes_per_element, std::string_view what) {
  const size_t start = offset_;
  const uint64_t count = VarU64();
  const uint64_t per = min_bytes_per_element == 0 ? 1 : min_bytes_per_element;
  // Division, not multiplication: count * per could overflow.
  if (count > remaining() / per) {
    FailAt(start, "count of " + std::to_string(count) + " " + std::string(what) +
                      " needs at least " + Plural(per, "byte") + " each, but only " +
                      Plural(remaining(), "byte") + " remain");
  }
  return count;
}

std::string ByteReader::String(uint64_t max_len) {
  const size_t start = offset_;
  const uint64_t len = VarU64();
  if (len > max_len) {
    FailAt(start, "string length " + std::to_string(len) + " exceeds the maximum of " +
                      std::to_string(max_len));
  }
  Need(len, "string");
  std::string out(reinterpret_cast<const char*>(data_.data() + offset_), static_cast<size_t>(len));
  offset_ += static_cast<size_t>(len);
  return out;
}

std::vector<double> ByteReader::F64Vector(std::string_view what) {
  const uint64_t count = ReadCount(sizeof(double), what);
  std::vector<double> out(static_cast<size_t>(count));
  F64Array(out);
  return out;
}

void ByteReader::ExpectEnd() const {
  if (remaining() != 0) {
    Fail("unexpected trailing data: " + Plural(remaining(), "byte") +
         " left after the expected end");
  }
}

void ByteReader::Fail(std::string_view message) const { FailAt(offset_, message); }

void ByteReader::FailAt(size_t at_offset, std::string_view message) const {
  throw DataError(context_ + ": at byte " + std::to_string(base_offset_ + at_offset) + ": " +
                  std::string(message));
}

void ByteReader::ThrowTruncated(uint64_t need, std::string_view what) const {
  throw DataError(context_ + ": truncated at byte " + std::to_string(base_offset_ + offset_) +
                  ": need " + Plural(need, "byte") + " for " + std::string(what) + ", " +
                  std::to_string(remaining()) + " remain");
}

void ByteReader::ThrowVarintTruncated(size_t start) const {
  const size_t have = data_.size() - start;
  throw DataError(context_ + ": truncated at byte " + std::to_string(base_offset_ + start) +
                  ": need at least " + Plural(have + 1, "byte") + " for varint, " +
                  std::to_string(have) + " remain");
}

void ByteReader::ThrowVarintOverlong(size_t start) const {
  FailAt(start, "invalid varint: longer than 10 bytes or larger than 2^64-1");
}

void ByteReader::ThrowVarintNonCanonical(size_t start) const {
  FailAt(start, "invalid varint: non-canonical encoding (redundant zero high byte)");
}

}  // namespace evermap
