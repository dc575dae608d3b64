// Little-endian binary encoding: ByteWriter builds a byte buffer, ByteReader
// decodes one without ever reading past its end.
//
// Encodings (all little-endian, no padding, no alignment):
//   U8/U16/U32/U64, I32/I64   fixed width, two's complement for signed
//   F32/F64                   IEEE 754 bit pattern (NaN payloads preserved)
//   Bool                      one byte, 0 or 1 (anything else is rejected)
//   VarU64                    LEB128: 7 bits per byte, low groups first, high
//                             bit = "more follows"; 1..10 bytes; the reader
//                             accepts only the shortest (canonical) encoding
//   VarI64                    zigzag (0,-1,1,-2,... -> 0,1,2,3,...) + VarU64
//   String                    VarU64 byte length + raw bytes (no terminator)
//   F64Array/F32Array         raw elements, no count (the caller stores it)
//   F64Vector                 VarU64 count + raw elements
//
// Hostile input: every ByteReader read checks the remaining size first and
// throws DataError "<context>: truncated at byte N: need K bytes for <what>,
// R remain". A length or count read from the data must never size an
// allocation directly; read it with ReadCount(), which rejects any count
// whose elements could not possibly fit in the bytes that remain. That bounds
// every allocation by the input size, whatever the length field says.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace evermap {

static_assert(std::endian::native == std::endian::little,
              "evermap's byte_io uses memcpy and assumes a little-endian host");
static_assert(sizeof(float) == 4 && sizeof(double) == 8);

// Longest LEB128 encoding of a uint64_t.
inline constexpr size_t kMaxVarintBytes = 10;

constexpr uint64_t ZigZagEncode(int64_t v) {
  return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63);
}
constexpr int64_t ZigZagDecode(uint64_t v) {
  return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1);
}

// Appends encoded values to an owned buffer. Writes never fail (other than
// std::bad_alloc). Small writes are a bounds check and a memcpy into spare
// room at the end of the buffer; bulk writes are one copy.
class ByteWriter {
 public:
  ByteWriter() = default;
  explicit ByteWriter(size_t reserve_bytes) { buffer_.reserve(reserve_bytes); }

  // Ensures room for `additional` more bytes without reallocation (grows
  // geometrically, so calling it before every small write stays cheap).
  void Reserve(size_t additional) {
    if (buffer_.size() - size_ < additional) Grow(additional);
  }

  void U8(uint8_t v) { Put(&v, 1); }
  void U16(uint16_t v) { Put(&v, sizeof v); }
  void U32(uint32_t v) { Put(&v, sizeof v); }
  void U64(uint64_t v) { Put(&v, sizeof v); }
  void I32(int32_t v) { Put(&v, sizeof v); }
  void I64(int64_t v) { Put(&v, sizeof v); }
  void F32(float v) { Put(&v, sizeof v); }
  void F64(double v) { Put(&v, sizeof v); }
  void Bool(bool v) { U8(v ? 1 : 0); }

  void VarU64(uint64_t v) {
    Reserve(kMaxVarintBytes);
    uint8_t* p = buffer_.data() + size_;
    size_t n = 0;
    while (v >= 0x80) {
      p[n++] = static_cast<uint8_t>(v) | 0x80;
      v >>= 7;
    }
    p[n++] = static_cast<uint8_t>(v);
    size_ += n;
  }
  void VarI64(int64_t v) { VarU64(ZigZagEncode(v)); }

  // VarU64 length + bytes.
  void String(std::string_view s) {
    VarU64(s.size());
    Put(s.data(), s.size());
  }
  // Raw bytes, no length.
  void Bytes(std::span<const uint8_t> bytes) { Put(bytes.data(), bytes.size()); }
  // Raw elements, no count: one bulk copy.
  void F64Array(std::span<const double> values) { Put(values.data(), values.size_bytes()); }
  void F32Array(std::span<const float> values) { Put(values.data(), values.size_bytes()); }
  // VarU64 count + raw elements; read back with ByteReader::F64Vector.
  void F64Vector(std::span<const double> values) {
    VarU64(values.size());
    F64Array(values);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  std::span<const uint8_t> bytes() const { return {buffer_.data(), size_}; }
  // Empties the writer but keeps its memory for reuse.
  void Clear() { size_ = 0; }
  // Moves the buffer out; the writer is empty afterwards and can be reused.
  std::vector<uint8_t> Take() {
    buffer_.resize(size_);
    size_ = 0;
    std::vector<uint8_t> out;
    out.swap(buffer_);
    return out;
  }

 private:
  void Put(const void* data, size_t n) {
    if (buffer_.size() - size_ >= n) {
      if (n != 0) std::memcpy(buffer_.data() + size_, data, n);  // data may be null if n == 0
      size_ += n;
    } else {
      PutSlow(static_cast<const uint8_t*>(data), n);
    }
  }
  void PutSlow(const uint8_t* data, size_t n);
  void Grow(size_t additional);

  // buffer_[0, size_) is the content; buffer_[size_, buffer_.size()) is
  // spare room (never exposed) that small writes fill in place.
  std::vector<uint8_t> buffer_;
  size_t size_ = 0;
};

// Decodes a byte span (which must outlive the reader). Every read checks the
// remaining size first and throws DataError naming the context, the byte
// position and what was expected; nothing reads out of bounds.
//
// `context` prefixes every message (e.g. "map.evtm chunk \"GRID\"").
// Positions in messages are `base_offset + offset()`, so a reader over a
// chunk payload can report positions within the whole file.
class ByteReader {
 public:
  ByteReader(std::span<const uint8_t> data, std::string context, uint64_t base_offset = 0)
      : data_(data), context_(std::move(context)), base_offset_(base_offset) {}

  uint8_t U8() {
    Need(1, "u8");
    return data_[offset_++];
  }
  uint16_t U16() { return Fixed<uint16_t>("u16"); }
  uint32_t U32() { return Fixed<uint32_t>("u32"); }
  uint64_t U64() { return Fixed<uint64_t>("u64"); }
  int32_t I32() { return Fixed<int32_t>("i32"); }
  int64_t I64() { return Fixed<int64_t>("i64"); }
  float F32() { return Fixed<float>("f32"); }
  double F64() { return Fixed<double>("f64"); }
  // One byte that must be 0 or 1.
  bool Bool();

  // LEB128; rejects truncation, more than 10 bytes, values above 2^64-1 and
  // non-canonical (zero-padded) encodings.
  uint64_t VarU64() {
    const size_t start = offset_;
    uint64_t result = 0;
    for (unsigned i = 0;; ++i) {
      if (offset_ >= data_.size()) [[unlikely]] {
        ThrowVarintTruncated(start);
      }
      const uint8_t b = data_[offset_++];
      if (i == kMaxVarintBytes - 1 && b > 1) [[unlikely]] {
        ThrowVarintOverlong(start);
      }
      result |= static_cast<uint64_t>(b & 0x7f) << (7 * i);
      if ((b & 0x80) == 0) {
        if (b == 0 && i > 0) [[unlikely]] {
          ThrowVarintNonCanonical(start);
        }
        return result;
      }
    }
  }
  int64_t VarI64() { return ZigZagDecode(VarU64()); }

  // Reads a VarU64 element count and checks that `count` elements of at
  // least `min_bytes_per_element` bytes each fit in the remaining bytes
  // (0 is treated as 1). THE defence against huge length fields: size
  // allocations only by counts obtained here (or by Bytes/String, which
  // check the same way). `what` names the elements in the error message.
  uint64_t ReadCount(uint64_t min_bytes_per_element, std::string_view what);

  // VarU64 length (at most max_len) + bytes.
  std::string String(uint64_t max_len);
  // A view of the next n bytes (valid as long as the underlying data).
  std::span<const uint8_t> Bytes(uint64_t n) {
    Need(n, "bytes");
    std::span<const uint8_t> out = data_.subspan(offset_, static_cast<size_t>(n));
    offset_ += static_cast<size_t>(n);
    return out;
  }
  void Skip(uint64_t n) { (void)Bytes(n); }
  // Fills `out` with raw elements (one bulk copy).
  void F64Array(std::span<double> out) { ReadRaw(out.data(), out.size_bytes(), "f64 array"); }
  void F32Array(std::span<float> out) { ReadRaw(out.data(), out.size_bytes(), "f32 array"); }
  // ReadCount(8, what) + that many f64; the counterpart of ByteWriter::F64Vector.
  std::vector<double> F64Vector(std::string_view what);

  // Throws DataError if any byte is left unread.
  void ExpectEnd() const;
  // Throws DataError "<context>: at byte <position>: <message>", for callers
  // that decode a value and find it invalid.
  [[noreturn]] void Fail(std::string_view message) const;
  // The same for a position other than the current one (e.g. where the
  // offending field started); `at_offset` is relative like offset().
  [[noreturn]] void FailAt(size_t at_offset, std::string_view message) const;

  size_t offset() const { return offset_; }
  size_t remaining() const { return data_.size() - offset_; }
  size_t size() const { return data_.size(); }
  bool AtEnd() const { return offset_ == data_.size(); }
  const std::string& context() const { return context_; }
  uint64_t base_offset() const { return base_offset_; }

 private:
  void Need(uint64_t n, const char* what) const {
    if (n > remaining()) [[unlikely]] {
      ThrowTruncated(n, what);
    }
  }
  template <class T>
  T Fixed(const char* what) {
    Need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return v;
  }
  void ReadRaw(void* out, size_t n, const char* what) {
    Need(n, what);
    if (n != 0) std::memcpy(out, data_.data() + offset_, n);
    offset_ += n;
  }

  [[noreturn]] void ThrowTruncated(uint64_t need, std::string_view what) const;
  [[noreturn]] void ThrowVarintTruncated(size_t start) const;
  [[noreturn]] void ThrowVarintOverlong(size_t start) const;
  [[noreturn]] void ThrowVarintNonCanonical(size_t start) const;

  std::span<const uint8_t> data_;
  size_t offset_ = 0;
  std::string context_;
  uint64_t base_offset_ = 0;
};

}  // namespace evermap
