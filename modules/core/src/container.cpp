#include "evermap/core/container.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>

#include "evermap/core/atomic_file.h"
#include "evermap/core/crc32.h"
#include "evermap/core/error.h"

namespace evermap {

namespace {

constexpr size_t kEndPayloadSize = 8;

uint32_t LoadU32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

uint64_t LoadU64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

void StoreU32(uint8_t* p, uint32_t v) { std::memcpy(p, &v, sizeof v); }
void StoreU64(uint8_t* p, uint64_t v) { std::memcpy(p, &v, sizeof v); }

std::string Hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", static_cast<unsigned>(v));
  return buf;
}

std::string HexBytes(std::span<const uint8_t> bytes) {
  std::string out;
  char buf[4];
  for (const uint8_t b : bytes) {
    if (!out.empty()) out += ' ';
    std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(b));
    out += buf;
  }
  return out.empty() ? std::string("nothing") : out;
}

std::string Bytes(uint64_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

std::array<uint8_t, Container::kHeaderSize> EncodeHeader(FourCC kind, uint32_t version) {
  std::array<uint8_t, Container::kHeaderSize> h{};
  std::memcpy(h.data(), Container::kMagic.data(), Container::kMagic.size());
  StoreU32(h.data() + 8, kind.code());
  StoreU32(h.data() + 12, version);
  StoreU32(h.data() + 16, Crc32(std::span<const uint8_t>(h.data(), 16)));
  return h;
}

std::array<uint8_t, Container::kChunkHeaderSize> EncodeChunkHeader(FourCC tag, uint64_t length) {
  std::array<uint8_t, Container::kChunkHeaderSize> h{};
  StoreU32(h.data(), tag.code());
  StoreU64(h.data() + 4, length);
  return h;
}

}  // namespace

// --- FourCC ------------------------------------------------------------------

std::string FourCC::ToString() const {
  std::string out;
  for (size_t i = 0; i < 4; ++i) {
    const auto c = static_cast<uint8_t>((*this)[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '"') {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(c));
      out += buf;
    }
  }
  return out;
}

std::string FourCC::Quoted() const { return '"' + ToString() + '"'; }

// --- ContainerWriter -----------------------------------------------------------

ContainerWriter::ContainerWriter(FourCC kind, uint32_t version) : kind_(kind), version_(version) {}

void ContainerWriter::Add(FourCC tag, std::vector<uint8_t> payload) {
  if (tag == Container::kEndTag) {
    throw UsageError("ContainerWriter: chunk tag " + tag.Quoted() +
                     " is reserved for the end chunk");
  }
  chunks_.push_back(Pending{tag, std::move(payload)});
}

uint64_t ContainerWriter::SerializedSize() const {
  uint64_t size = Container::kHeaderSize + Container::kChunkOverhead + kEndPayloadSize;
  for (const Pending& c : chunks_) size += Container::kChunkOverhead + c.payload.size();
  return size;
}

std::vector<uint8_t> ContainerWriter::Serialize() const {
  std::vector<uint8_t> out;
  SerializeTo(out);
  return out;
}

void ContainerWriter::SerializeTo(std::vector<uint8_t>& out) const {
  out.clear();
  out.reserve(static_cast<size_t>(SerializedSize()));
  const auto header = EncodeHeader(kind_, version_);
  out.insert(out.end(), header.begin(), header.end());
  const auto append_chunk = [&out](FourCC tag, std::span<const uint8_t> payload) {
    const size_t start = out.size();
    const auto head = EncodeChunkHeader(tag, payload.size());
    out.insert(out.end(), head.begin(), head.end());
    out.insert(out.end(), payload.begin(), payload.end());
    const uint32_t crc = Crc32(std::span<const uint8_t>(out.data() + start, out.size() - start));
    uint8_t crc_bytes[4];
    StoreU32(crc_bytes, crc);
    out.insert(out.end(), crc_bytes, crc_bytes + 4);
  };
  for (const Pending& c : chunks_) append_chunk(c.tag, c.payload);
  uint8_t count[kEndPayloadSize];
  StoreU64(count, chunks_.size());
  append_chunk(Container::kEndTag, count);
}

void ContainerWriter::WriteFile(const std::string& path) const {
  AtomicFileWriter file(path);
  file.Write(EncodeHeader(kind_, version_));
  const auto write_chunk = [&file](FourCC tag, std::span<const uint8_t> payload) {
    const auto head = EncodeChunkHeader(tag, payload.size());
    file.Write(head);
    file.Write(payload);
    uint8_t crc_bytes[4];
    StoreU32(crc_bytes, Crc32(payload, Crc32(head)));
    file.Write(crc_bytes);
  };
  for (const Pending& c : chunks_) write_chunk(c.tag, c.payload);
  uint8_t count[kEndPayloadSize];
  StoreU64(count, chunks_.size());
  write_chunk(Container::kEndTag, count);
  file.Commit();
}

// --- Container -----------------------------------------------------------------

Container Container::Parse(std::span<const uint8_t> bytes, std::string source_name,
                           FourCC expected_kind, uint32_t max_supported_version) {
  return Parse(std::vector<uint8_t>(bytes.begin(), bytes.end()), std::move(source_name),
               expected_kind, max_supported_version);
}

Container Container::Parse(std::vector<uint8_t> bytes, std::string source_name,
                           FourCC expected_kind, uint32_t max_supported_version) {
  Container c;
  c.bytes_ = std::move(bytes);
  c.source_name_ = std::move(source_name);
  c.Validate(expected_kind, max_supported_version);
  return c;
}

Container Container::ReadFile(const std::string& path, FourCC expected_kind,
                              uint32_t max_supported_version, uint64_t max_bytes) {
  return Parse(ReadFileBytes(path, max_bytes, "an evermap binary file"), path, expected_kind, max_supported_version);
}

void Container::Validate(FourCC expected_kind, uint32_t max_supported_version) {
  const uint8_t* const data = bytes_.data();
  const size_t size = bytes_.size();
  const auto fail = [&](const std::string& where, const std::string& what) {
    throw DataError(source_name_ + ": " + where + ": " + what);
  };

  // Header.
  if (size == 0) fail("at byte 0", "not an evermap file: the file is empty");
  if (size < kHeaderSize && std::memcmp(data, kMagic.data(), std::min(size, kMagic.size())) == 0) {
    fail("at byte 0", "truncated header: the file has " + Bytes(size) + ", the header needs " +
                          Bytes(kHeaderSize));
  }
  if (size < kMagic.size() || std::memcmp(data, kMagic.data(), kMagic.size()) != 0) {
    const std::span<const uint8_t> found(data, std::min(size, kMagic.size()));
    std::string hint;
    if (size >= 4 && std::memcmp(data, kMagic.data(), 4) == 0) {
      // Starts like an evermap file: were its CR/LF bytes converted by a
      // text-mode copy (CR LF -> LF, or LF -> CR LF)?
      static constexpr uint8_t kCrLfToLf[] = {0x89, 'E', 'V', 'M', '\n', 0x1a, '\n'};
      static constexpr uint8_t kLfToCrLf[] = {0x89, 'E', 'V', 'M', '\r', '\n', 0x1a, '\r', '\n'};
      static constexpr uint8_t kLfToCrLfAll[] = {0x89, 'E',  'V',  'M',  '\r',
                                                 '\r', '\n', 0x1a, '\r', '\n'};
      const auto starts_with = [&](std::span<const uint8_t> prefix) {
        return size >= prefix.size() && std::memcmp(data, prefix.data(), prefix.size()) == 0;
      };
      hint = starts_with(kCrLfToLf) || starts_with(kLfToCrLf) || starts_with(kLfToCrLfAll)
                 ? "; its line endings were converted (copied in text mode?)"
                 : "; the file signature is corrupt";
    }
    fail("at byte 0", "not an evermap file: expected the magic bytes " + HexBytes(kMagic) +
                          ", found " + HexBytes(found) + hint);
  }
  const uint32_t stored_header_crc = LoadU32(data + 16);
  const uint32_t header_crc = Crc32(std::span<const uint8_t>(data, 16));
  if (stored_header_crc != header_crc) {
    fail("header at byte 0", "checksum mismatch (stored " + Hex32(stored_header_crc) +
                                 ", computed " + Hex32(header_crc) + "); the file is corrupt");
  }
  kind_ = FourCC::FromCode(LoadU32(data + 8));
  version_ = LoadU32(data + 12);
  if (kind_ != expected_kind) {
    fail("at byte 8", "is a " + kind_.Quoted() + " file, expected " + expected_kind.Quoted());
  }
  if (version_ > max_supported_version) {
    fail("at byte 12", kind_.Quoted() + " format version " + std::to_string(version_) +
                           " is newer than this program supports (at most " +
                           std::to_string(max_supported_version) +
                           "); it was written by a newer evermap");
  }

  // Chunks. Every check is done against the bytes that remain before the
  // length is used for anything.
  size_t pos = kHeaderSize;
  for (size_t index = 0;; ++index) {
    if (pos == size) {
      fail("at byte " + std::to_string(pos),
           "truncated: the file ends after " + std::to_string(index) +
               (index == 1 ? " chunk" : " chunks") + " without the end chunk");
    }
    if (size - pos < kChunkHeaderSize) {
      fail("chunk #" + std::to_string(index) + " at byte " + std::to_string(pos),
           "truncated: need " + Bytes(kChunkHeaderSize) + " for the chunk tag and length, " +
               std::to_string(size - pos) + " remain");
    }
    const FourCC tag = FourCC::FromCode(LoadU32(data + pos));
    const uint64_t length = LoadU64(data + pos + 4);
    // Built only for messages, not for every chunk.
    const auto where = [&] {
      return "chunk #" + std::to_string(index) + " " + tag.Quoted() + " at byte " +
             std::to_string(pos);
    };
    const size_t available = size - pos - kChunkHeaderSize;  // payload + CRC
    if (length > available || available - length < 4) {
      fail(where(), "payload length " + std::to_string(length) +
                        " plus its 4-byte checksum exceeds the " + Bytes(available) +
                        " that remain in the file (truncated or corrupt)");
    }
    const size_t chunk_bytes = kChunkHeaderSize + static_cast<size_t>(length);
    const uint32_t stored_crc = LoadU32(data + pos + chunk_bytes);
    const uint32_t crc = Crc32(std::span<const uint8_t>(data + pos, chunk_bytes));
    if (stored_crc != crc) {
      fail(where(), "checksum mismatch (payload of " + Bytes(length) + ", stored " +
                        Hex32(stored_crc) + ", computed " + Hex32(crc) + "); the file is corrupt");
    }
    const std::span<const uint8_t> payload(data + pos + kChunkHeaderSize,
                                           static_cast<size_t>(length));
    const size_t next = pos + chunk_bytes + 4;
    if (tag == kEndTag) {
      if (length != kEndPayloadSize) {
        fail(where(), "end chunk has payload length " + std::to_string(length) + ", expected " +
                          std::to_string(kEndPayloadSize));
      }
      const uint64_t recorded = LoadU64(payload.data());
      if (recorded != index) {
        fail(where(), "end chunk records " + std::to_string(recorded) +
                          " chunks but the file has " + std::to_string(index) +
                          " (a chunk was removed or inserted)");
      }
      if (next != size) {
        fail("at byte " + std::to_string(next),
             Bytes(size - next) + " of unexpected data after the end chunk");
      }
      return;
    }
    chunks_.push_back(ContainerChunk{tag, payload, index, pos});
    pos = next;
  }
}

std::vector<ContainerChunk> Container::Chunks(FourCC tag) const {
  std::vector<ContainerChunk> out;
  for (const ContainerChunk& c : chunks_) {
    if (c.tag == tag) out.push_back(c);
  }
  return out;
}

size_t Container::Count(FourCC tag) const {
  size_t n = 0;
  for (const ContainerChunk& c : chunks_) n += c.tag == tag ? 1 : 0;
  return n;
}

const ContainerChunk* Container::Find(FourCC tag) const {
  const ContainerChunk* found = nullptr;
  size_t n = 0;
  for (const ContainerChunk& c : chunks_) {
    if (c.tag != tag) continue;
    if (found == nullptr) found = &c;
    ++n;
  }
  if (n > 1) {
    std::string indices;
    size_t listed = 0;
    for (const ContainerChunk& c : chunks_) {
      if (c.tag != tag) continue;
      if (listed == 8) {
        indices += ", ...";
        break;
      }
      indices += (listed++ == 0 ? "#" : ", #") + std::to_string(c.index);
    }
    throw DataError(source_name_ + ": chunk " + tag.Quoted() + " appears " + std::to_string(n) +
                    " times (chunks " + indices + "), expected exactly once");
  }
  return found;
}

const ContainerChunk& Container::Get(FourCC tag) const {
  const ContainerChunk* c = Find(tag);
  if (c == nullptr) {
    // Distinct tags present, in order of first appearance (capped).
    std::vector<FourCC> tags;
    for (const ContainerChunk& other : chunks_) {
      if (std::find(tags.begin(), tags.end(), other.tag) == tags.end()) tags.push_back(other.tag);
      if (tags.size() > 16) break;
    }
    std::string present;
    for (size_t i = 0; i < tags.size(); ++i) {
      present += (i == 0 ? "" : ", ") + (i == 16 ? std::string("...") : tags[i].Quoted());
    }
    throw DataError(
        source_name_ + ": missing required chunk " + tag.Quoted() + " in this " + kind_.Quoted() +
        " file (chunks present: " + (present.empty() ? std::string("none") : present) + ")");
  }
  return *c;
}

std::string Container::Describe(const ContainerChunk& chunk) const {
  return source_name_ + " chunk #" + std::to_string(chunk.index) + " " + chunk.tag.Quoted();
}

ByteReader Container::Reader(const ContainerChunk& chunk) const {
  return ByteReader(chunk.payload, Describe(chunk), chunk.payload_offset());
}

}  // namespace evermap
