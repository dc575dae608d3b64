// The evermap container: the checksummed binary file format every evermap
// module stores its data in (spectral models, temporal maps, bundles...).
//
// Layout (all integers little-endian):
//
//   offset  size  field
//   ------  ----  -----------------------------------------------------------
//   0       8     magic 89 45 56 4D 0D 0A 1A 0A  ("\x89EVM\r\n\x1a\n")
//   8       4     kind FourCC, chosen by the writer ("FREM", "EVTM", ...)
//   12      4     uint32 format version of that kind, chosen by the writer
//   16      4     uint32 CRC-32 of bytes 0..15
//   20      ...   chunks, back to back, each:
//                   4  tag FourCC
//                   8  uint64 payload length L
//                   L  payload (no alignment, no padding)
//                   4  uint32 CRC-32 of tag + length + payload
//   ...     24    end chunk: tag "END\0", L = 8, payload = uint64 number of
//                 chunks before it, CRC-32. Nothing may follow it.
//
// Like PNG's signature, the magic starts with a non-ASCII byte (so the file
// is not taken for text) and contains CR LF, ^Z and LF, so both directions
// of text-mode line-ending conversion and non-evermap files are detected
// before anything else is read. The end chunk makes a file cut exactly at a
// chunk boundary detectably truncated, and its count catches a whole chunk
// dropped or inserted. The CRC-32s catch every 1-3 bit error in a chunk.
//
// The container layout itself is fixed; the per-kind version numbers the
// payload formats. Tags may repeat; order is preserved. Reading validates
// the whole file before any payload is handed out, and no length field is
// trusted: a chunk length is checked against the bytes that remain before
// anything is sized by it. Errors are DataError messages naming the source,
// the chunk (index and tag), the byte offset and what was expected.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "evermap/core/byte_io.h"

namespace evermap {

// A four-byte tag. FourCC("GRID") from a 4-character literal, or from four
// chars for tags with non-printable bytes. Stored in file order.
class FourCC {
 public:
  constexpr FourCC() = default;
  // NOLINTNEXTLINE(google-explicit-constructor): FourCC tags read best as literals.
  constexpr FourCC(const char (&text)[5]) : FourCC(text[0], text[1], text[2], text[3]) {}
  constexpr FourCC(char a, char b, char c, char d)
      : code_(Byte(a) | Byte(b) << 8 | Byte(c) << 16 | Byte(d) << 24) {}

  // The four bytes read as a little-endian uint32 (byte 0 = first char).
  static constexpr FourCC FromCode(uint32_t code) {
    FourCC f;
    f.code_ = code;
    return f;
  }
  constexpr uint32_t code() const { return code_; }
  constexpr char operator[](size_t i) const { return static_cast<char>(code_ >> (8 * i)); }

  // The four characters, with bytes outside printable ASCII, '\' and '"'
  // written as \xNN: "FREM", "END\x00".
  std::string ToString() const;
  // ToString() in double quotes, for messages: "\"FREM\"".
  std::string Quoted() const;

  friend constexpr bool operator==(const FourCC&, const FourCC&) = default;
  // NOLINTNEXTLINE(modernize-use-nullptr): false positive on defaulted <=>.
  friend constexpr auto operator<=>(const FourCC&, const FourCC&) = default;

 private:
  static constexpr uint32_t Byte(char c) { return static_cast<uint8_t>(c); }
  uint32_t code_ = 0;
};

// One chunk of a parsed Container. `payload` points into the Container.
struct ContainerChunk {
  FourCC tag;
  std::span<const uint8_t> payload;
  size_t index = 0;     // position among the container's chunks (0-based)
  uint64_t offset = 0;  // file offset of the chunk's tag
  uint64_t payload_offset() const { return offset + 12; }
};

// Builds a container in memory and writes it out.
class ContainerWriter {
 public:
  ContainerWriter(FourCC kind, uint32_t version);

  // Appends a chunk. UsageError for the reserved end tag.
  void Add(FourCC tag, std::vector<uint8_t> payload);
  void Add(FourCC tag, ByteWriter&& payload) { Add(tag, payload.Take()); }
  void Add(FourCC tag, std::span<const uint8_t> payload) {
    Add(tag, std::vector<uint8_t>(payload.begin(), payload.end()));
  }

  FourCC kind() const { return kind_; }
  uint32_t version() const { return version_; }
  size_t chunk_count() const { return chunks_.size(); }
  // Exact size of Serialize()'s result.
  uint64_t SerializedSize() const;

  std::vector<uint8_t> Serialize() const;
  // Serialize() into `out`, replacing its content but reusing its capacity
  // (saves the page faults of a fresh buffer when serializing repeatedly).
  void SerializeTo(std::vector<uint8_t>& out) const;
  // Streams the container to `path` atomically (AtomicFileWriter): the file
  // is either the old one or the complete new one. IoError on failure.
  void WriteFile(const std::string& path) const;

 private:
  struct Pending {
    FourCC tag;
    std::vector<uint8_t> payload;
  };
  FourCC kind_;
  uint32_t version_;
  std::vector<Pending> chunks_;
};

// A validated container: owns the file bytes; chunk payloads are views into
// them. Move-only (moving keeps the views valid).
class Container {
 public:
  static constexpr std::array<uint8_t, 8> kMagic = {0x89, 'E', 'V', 'M', '\r', '\n', 0x1a, '\n'};
  static constexpr size_t kHeaderSize = 20;
  static constexpr size_t kChunkHeaderSize = 12;  // tag + length
  static constexpr size_t kChunkOverhead = 16;    // tag + length + CRC
  static constexpr FourCC kEndTag{'E', 'N', 'D', '\0'};
  // ReadFile's default limit on the file size.
  static constexpr uint64_t kDefaultMaxFileBytes = uint64_t{16} << 30;

  // Validates `bytes` completely (see the layout above) and throws DataError
  // on the first problem. `source_name` (usually the path) prefixes every
  // message. The kind must equal `expected_kind` and the version must not
  // exceed `max_supported_version`. The span overload copies the bytes once;
  // the vector overload takes them over.
  static Container Parse(std::span<const uint8_t> bytes, std::string source_name,
                         FourCC expected_kind, uint32_t max_supported_version);
  static Container Parse(std::vector<uint8_t> bytes, std::string source_name, FourCC expected_kind,
                         uint32_t max_supported_version);
  // ReadFileBytes(path, max_bytes) + Parse. IoError if unreadable.
  static Container ReadFile(const std::string& path, FourCC expected_kind,
                            uint32_t max_supported_version,
                            uint64_t max_bytes = kDefaultMaxFileBytes);

  Container(Container&&) noexcept = default;
  Container& operator=(Container&&) noexcept = default;
  Container(const Container&) = delete;
  Container& operator=(const Container&) = delete;

  FourCC kind() const { return kind_; }
  uint32_t version() const { return version_; }
  const std::string& source_name() const { return source_name_; }
  // All chunks in file order (without the end chunk).
  const std::vector<ContainerChunk>& chunks() const { return chunks_; }
  // The whole file.
  std::span<const uint8_t> bytes() const { return bytes_; }

  // Chunks with `tag`, in file order (possibly none).
  std::vector<ContainerChunk> Chunks(FourCC tag) const;
  size_t Count(FourCC tag) const;
  bool Has(FourCC tag) const { return Count(tag) != 0; }
  // The one chunk with `tag`; DataError if it is missing or repeated.
  const ContainerChunk& Get(FourCC tag) const;
  // The one chunk with `tag` or nullptr if none; DataError if repeated.
  const ContainerChunk* Find(FourCC tag) const;

  // A reader over a chunk's payload whose messages name the source and the
  // chunk and give file offsets: "map.evtm chunk #2 \"GRID\": truncated at
  // byte 1234: need 8 bytes for f64, 3 remain".
  ByteReader Reader(const ContainerChunk& chunk) const;
  ByteReader Reader(FourCC tag) const { return Reader(Get(tag)); }
  // "<source> chunk #2 \"GRID\"", for callers' own messages.
  std::string Describe(const ContainerChunk& chunk) const;

 private:
  Container() = default;
  void Validate(FourCC expected_kind, uint32_t max_supported_version);

  std::vector<uint8_t> bytes_;
  std::string source_name_;
  FourCC kind_;
  uint32_t version_ = 0;
  std::vector<ContainerChunk> chunks_;
};

}  // namespace evermap
