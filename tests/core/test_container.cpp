#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "evermap/core/atomic_file.h"
#include "evermap/core/container.h"
#include "evermap/core/crc32.h"
#include "evermap/core/error.h"
#include "error_messages.h"

namespace evermap {
namespace {

namespace fs = std::filesystem;

constexpr FourCC kKind("EVTM");

using evermap::testing::DataErrorMessage;

bool Contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

class ScopedTempDir {
 public:
  ScopedTempDir() {
    std::string tmpl = (fs::temp_directory_path() / "evermap_container_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~ScopedTempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// A small container with a few chunk shapes, serialized.
std::vector<uint8_t> SmallContainer() {
  ContainerWriter w(kKind, 2);
  w.Add("HEAD", std::vector<uint8_t>{1, 2, 3});
  w.Add("NONE", std::vector<uint8_t>{});
  ByteWriter cells;
  cells.VarU64(2);
  cells.F64(0.5);
  w.Add("CELL", std::move(cells));
  return w.Serialize();
}

// The 20-byte header of a kKind v2 file.
std::vector<uint8_t> HeaderOnly() {
  auto bytes = ContainerWriter(kKind, 2).Serialize();
  bytes.resize(Container::kHeaderSize);
  return bytes;
}

void AppendRawChunk(std::vector<uint8_t>& out, FourCC tag, uint64_t length,
                    std::span<const uint8_t> payload, bool valid_crc = true) {
  const size_t start = out.size();
  ByteWriter w;
  w.U32(tag.code());
  w.U64(length);
  w.Bytes(payload);
  const auto head = w.Take();
  out.insert(out.end(), head.begin(), head.end());
  uint32_t crc = Crc32(std::span<const uint8_t>(out.data() + start, out.size() - start));
  if (!valid_crc) crc ^= 1;
  ByteWriter c;
  c.U32(crc);
  const auto crc_bytes = c.Take();
  out.insert(out.end(), crc_bytes.begin(), crc_bytes.end());
}

void AppendEndChunk(std::vector<uint8_t>& out, uint64_t count) {
  ByteWriter w;
  w.U64(count);
  AppendRawChunk(out, Container::kEndTag, 8, w.bytes());
}

Container ParseSmall(std::span<const uint8_t> bytes) {
  return Container::Parse(bytes, "small.evtm", kKind, 2);
}

TEST(FourCC, LiteralsCodesAndPrintableForm) {
  constexpr FourCC grid("GRID");
  static_assert(grid[0] == 'G' && grid[3] == 'D');
  static_assert(grid.code() == 0x44495247u);  // "GRID" read little-endian
  static_assert(FourCC::FromCode(grid.code()) == grid);
  static_assert(FourCC("ABCD") < FourCC("ABCE"));
  EXPECT_EQ(grid.ToString(), "GRID");
  EXPECT_EQ(grid.Quoted(), "\"GRID\"");
  EXPECT_EQ(Container::kEndTag.ToString(), "END\\x00");
  EXPECT_EQ(FourCC('a', '\n', '"', '\xFF').ToString(), "a\\x0A\\x22\\xFF");
  EXPECT_NE(FourCC("FREM"), FourCC("EVTM"));
}

TEST(Container, SerializedLayoutMatchesTheDocumentation) {
  const auto bytes = SmallContainer();
  ContainerWriter w(kKind, 2);
  w.Add("HEAD", std::vector<uint8_t>{1, 2, 3});
  w.Add("NONE", std::vector<uint8_t>{});
  w.Add("CELL", std::vector<uint8_t>(9));
  EXPECT_EQ(w.SerializedSize(), bytes.size());
  ASSERT_EQ(bytes.size(), 20u + (16 + 3) + 16 + (16 + 9) + 24);

  EXPECT_EQ(std::memcmp(bytes.data(),
                        "\x89"
                        "EVM\r\n\x1a\n",
                        8),
            0);
  EXPECT_EQ(std::memcmp(bytes.data() + 8, "EVTM", 4), 0);
  ByteReader r(bytes, "layout");
  r.Skip(12);
  EXPECT_EQ(r.U32(), 2u);  // version
  EXPECT_EQ(r.U32(), Crc32(std::span<const uint8_t>(bytes.data(), 16)));
  EXPECT_EQ(r.U32(), FourCC("HEAD").code());
  EXPECT_EQ(r.U64(), 3u);
  r.Skip(3);
  EXPECT_EQ(r.U32(), Crc32(std::span<const uint8_t>(bytes.data() + 20, 15)));
  // The end chunk closes the file and records the chunk count.
  ByteReader end(std::span<const uint8_t>(bytes).last(24), "end");
  EXPECT_EQ(end.U32(), Container::kEndTag.code());
  EXPECT_EQ(end.U64(), 8u);
  EXPECT_EQ(end.U64(), 3u);
}

TEST(Container, RoundTripsChunksInOrder) {
  std::mt19937_64 rng(42);
  std::vector<uint8_t> large(3'000'001);
  for (auto& b : large) b = static_cast<uint8_t>(rng());

  ContainerWriter w("FREM", 7);
  w.Add("META", std::vector<uint8_t>{'h', 'i'});
  w.Add("EMPT", std::vector<uint8_t>{});
  w.Add("BIG!", std::span<const uint8_t>(large));
  w.Add("META", std::vector<uint8_t>{'2'});
  EXPECT_THROW(w.Add(Container::kEndTag, std::vector<uint8_t>{}), UsageError);
  EXPECT_EQ(w.chunk_count(), 4u);
  auto bytes = w.Serialize();

  const Container by_span = Container::Parse(std::span<const uint8_t>(bytes), "mem", "FREM", 7);
  const Container c = Container::Parse(std::move(bytes), "mem", "FREM", 9);
  for (const Container* p : {&by_span, &c}) {
    EXPECT_EQ(p->kind(), FourCC("FREM"));
    EXPECT_EQ(p->version(), 7u);
    ASSERT_EQ(p->chunks().size(), 4u);
    EXPECT_EQ(p->chunks()[0].tag, FourCC("META"));
    EXPECT_EQ(p->chunks()[1].payload.size(), 0u);
    EXPECT_EQ(p->chunks()[2].index, 2u);
    EXPECT_EQ(p->chunks()[0].offset, 20u);
    EXPECT_EQ(p->chunks()[1].offset, 20u + 16 + 2);
    const auto big = p->Get("BIG!").payload;
    EXPECT_TRUE(std::equal(big.begin(), big.end(), large.begin(), large.end()));
    EXPECT_EQ(big.data(), p->bytes().data() + p->chunks()[2].payload_offset());
  }
  EXPECT_EQ(c.Count("META"), 2u);
  EXPECT_TRUE(c.Has("EMPT"));
  EXPECT_FALSE(c.Has("NOPE"));
  EXPECT_EQ(c.Find("NOPE"), nullptr);
  const auto metas = c.Chunks("META");
  ASSERT_EQ(metas.size(), 2u);
  EXPECT_EQ(metas[1].payload[0], '2');

  // Moving keeps payload views valid.
  Container moved = Container::Parse(w.Serialize(), "mem", "FREM", 7);
  const uint8_t* before = moved.Get("BIG!").payload.data();
  Container target = std::move(moved);
  EXPECT_EQ(target.Get("BIG!").payload.data(), before);
}

TEST(Container, EmptyContainerRoundTrips) {
  const auto bytes = ContainerWriter(kKind, 0).Serialize();
  EXPECT_EQ(bytes.size(), 44u);
  const Container c = Container::Parse(std::span<const uint8_t>(bytes), "empty", kKind, 0);
  EXPECT_TRUE(c.chunks().empty());
  EXPECT_EQ(DataErrorMessage([&] { c.Get("GRID"); }),
            "empty: missing required chunk \"GRID\" in this \"EVTM\" file (chunks present: none)");
}

TEST(Container, GetRejectsMissingAndRepeatedTags) {
  const Container c = ParseSmall(SmallContainer());
  EXPECT_EQ(DataErrorMessage([&] { c.Get("GRID"); }),
            "small.evtm: missing required chunk \"GRID\" in this \"EVTM\" file (chunks present: "
            "\"HEAD\", \"NONE\", \"CELL\")");
  ContainerWriter w(kKind, 1);
  w.Add("DUPE", std::vector<uint8_t>{1});
  w.Add("OTHR", std::vector<uint8_t>{});
  w.Add("DUPE", std::vector<uint8_t>{2});
  const Container d = Container::Parse(w.Serialize(), "dupes.evtm", kKind, 1);
  const std::string msg = DataErrorMessage([&] { d.Get("DUPE"); });
  EXPECT_EQ(msg,
            "dupes.evtm: chunk \"DUPE\" appears 2 times (chunks #0, #2), expected exactly once");
  EXPECT_THROW(d.Find("DUPE"), DataError);
  EXPECT_EQ(d.Chunks("DUPE").size(), 2u);
}

TEST(Container, ChunkReaderReportsSourceChunkAndFileOffset) {
  const Container c = ParseSmall(SmallContainer());
  ByteReader r = c.Reader("CELL");
  EXPECT_EQ(r.VarU64(), 2u);
  EXPECT_EQ(r.F64(), 0.5);
  const uint64_t end_offset = c.Get("CELL").payload_offset() + 9;
  EXPECT_EQ(DataErrorMessage([&] { r.F64(); }), "small.evtm chunk #2 \"CELL\": truncated at byte " +
                                                    std::to_string(end_offset) +
                                                    ": need 8 bytes for f64, 0 remain");
  EXPECT_EQ(c.Describe(c.Get("HEAD")), "small.evtm chunk #0 \"HEAD\"");
}

TEST(Container, EveryTruncationIsRejected) {
  const auto bytes = SmallContainer();
  ASSERT_NO_THROW(ParseSmall(bytes));
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::span<const uint8_t> prefix(bytes.data(), n);
    const std::string msg = DataErrorMessage([&] { ParseSmall(prefix); });
    EXPECT_EQ(msg.rfind("small.evtm: ", 0), 0u) << "cut at " << n << ": " << msg;
    EXPECT_TRUE(Contains(msg, "at byte")) << "cut at " << n << ": " << msg;
  }
  // A cut exactly at a chunk boundary is reported as a missing end chunk.
  const std::span<const uint8_t> at_boundary(bytes.data(), bytes.size() - 24);
  EXPECT_EQ(DataErrorMessage([&] { ParseSmall(at_boundary); }),
            "small.evtm: at byte " + std::to_string(bytes.size() - 24) +
                ": truncated: the file ends after 3 chunks without the end chunk");
  for (const size_t n : {size_t{5}, size_t{12}}) {
    EXPECT_EQ(DataErrorMessage([&] { ParseSmall(std::span<const uint8_t>(bytes.data(), n)); }),
              "small.evtm: at byte 0: truncated header: the file has " + std::to_string(n) +
                  " bytes, the header needs 20 bytes");
  }
}

TEST(Container, EverySingleBitFlipIsRejected) {
  const auto original = SmallContainer();
  size_t rejected = 0;
  for (size_t byte = 0; byte < original.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bytes = original;
      bytes[byte] ^= static_cast<uint8_t>(1u << bit);
      try {
        ParseSmall(bytes);
        ADD_FAILURE() << "flip of bit " << bit << " of byte " << byte << " was accepted";
      } catch (const DataError& e) {
        ++rejected;
        EXPECT_EQ(std::string(e.what()).rfind("small.evtm: ", 0), 0u) << e.what();
      }
    }
  }
  EXPECT_EQ(rejected, original.size() * 8);
}

TEST(Container, HugeLengthFieldsAreRejectedBeforeUse) {
  for (const uint64_t length :
       {uint64_t{1} << 63, std::numeric_limits<uint64_t>::max(),
        std::numeric_limits<uint64_t>::max() - 3, uint64_t{1} << 40, uint64_t{5}}) {
    auto bytes = HeaderOnly();
    const std::vector<uint8_t> payload = {1, 2, 3, 4};  // only 4 bytes follow the length
    AppendRawChunk(bytes, "DATA", length, payload);
    // With the CRC the chunk has 8 bytes after its length: 5 is one too many
    // for a 4-byte CRC to follow.
    const std::string msg = DataErrorMessage([&] { ParseSmall(bytes); });
    EXPECT_EQ(msg, "small.evtm: chunk #0 \"DATA\" at byte 20: payload length " +
                       std::to_string(length) +
                       " plus its 4-byte checksum exceeds the 8 bytes that remain in the file "
                       "(truncated or corrupt)");
  }
  // Through ReadFile as well (the file is 40 bytes; nothing sized by the field).
  ScopedTempDir dir;
  auto bytes = HeaderOnly();
  AppendRawChunk(bytes, "DATA", uint64_t{1} << 63, {});
  WriteFileAtomically(dir.File("huge.evtm"), bytes);
  const std::string msg =
      DataErrorMessage([&] { Container::ReadFile(dir.File("huge.evtm"), kKind, 2); });
  EXPECT_TRUE(Contains(msg, dir.File("huge.evtm") + ": chunk #0 \"DATA\" at byte 20")) << msg;
  EXPECT_TRUE(Contains(msg, "9223372036854775808")) << msg;
}

TEST(Container, RejectsNonEvermapFiles) {
  const std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13};
  EXPECT_EQ(DataErrorMessage([&] { ParseSmall(png); }),
            "small.evtm: at byte 0: not an evermap file: expected the magic bytes 89 45 56 4D "
            "0D 0A 1A 0A, found 89 50 4E 47 0D 0A 1A 0A");
  const std::string text = "[section]\nkey = value\n";
  const std::vector<uint8_t> text_bytes(text.begin(), text.end());
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(text_bytes); }), "not an evermap file"));
  EXPECT_EQ(DataErrorMessage([&] { ParseSmall(std::vector<uint8_t>{}); }),
            "small.evtm: at byte 0: not an evermap file: the file is empty");
  const std::vector<uint8_t> short_text = {'a', 'b'};
  EXPECT_EQ(DataErrorMessage([&] { ParseSmall(short_text); }),
            "small.evtm: at byte 0: not an evermap file: expected the magic bytes 89 45 56 4D "
            "0D 0A 1A 0A, found 61 62");

  // CR LF -> LF conversion (text-mode copy) is recognised as such.
  auto mangled = SmallContainer();
  mangled.erase(mangled.begin() + 4);  // drop the CR
  EXPECT_TRUE(
      Contains(DataErrorMessage([&] { ParseSmall(mangled); }), "line endings were converted"));
  // LF -> CR LF as well.
  auto crlf = SmallContainer();
  crlf.insert(crlf.begin() + 7, '\r');
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(crlf); }), "line endings were converted"));
  // Any other damage to the signature.
  auto damaged = SmallContainer();
  damaged[5] = 'x';
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(damaged); }), "signature is corrupt"));
}

TEST(Container, RejectsWrongKindAndFutureVersion) {
  const auto bytes = SmallContainer();
  EXPECT_EQ(DataErrorMessage([&] { Container::Parse(bytes, "model.frem", "FREM", 2); }),
            "model.frem: at byte 8: is a \"EVTM\" file, expected \"FREM\"");
  EXPECT_EQ(DataErrorMessage([&] { Container::Parse(bytes, "old.evtm", kKind, 1); }),
            "old.evtm: at byte 12: \"EVTM\" format version 2 is newer than this program "
            "supports (at most 1); it was written by a newer evermap");
  EXPECT_NO_THROW(Container::Parse(bytes, "new.evtm", kKind, 3));
}

TEST(Container, RejectsCorruptHeaderAndChunkChecksums) {
  auto bytes = SmallContainer();
  bytes[12] ^= 0x01;  // version field: caught by the header CRC, not misread
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(bytes); }),
                       "small.evtm: header at byte 0: checksum mismatch (stored 0x"));

  auto body = HeaderOnly();
  AppendRawChunk(body, "DATA", 2, std::vector<uint8_t>{7, 7}, /*valid_crc=*/false);
  AppendEndChunk(body, 1);
  const std::string msg = DataErrorMessage([&] { ParseSmall(body); });
  EXPECT_TRUE(Contains(msg,
                       "small.evtm: chunk #0 \"DATA\" at byte 20: checksum mismatch (payload "
                       "of 2 bytes, stored 0x"))
      << msg;
}

TEST(Container, RejectsTrailingDataAndRemovedChunks) {
  auto bytes = SmallContainer();
  const size_t size = bytes.size();
  bytes.push_back(0);
  EXPECT_EQ(DataErrorMessage([&] { ParseSmall(bytes); }),
            "small.evtm: at byte " + std::to_string(size) +
                ": 1 byte of unexpected data after the end chunk");
  // A second, complete container appended is trailing data too.
  auto twice = SmallContainer();
  const auto again = SmallContainer();
  twice.insert(twice.end(), again.begin(), again.end());
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(twice); }),
                       "bytes of unexpected data after the end chunk"));

  // Dropping a whole valid chunk ("NONE", 16 bytes at 39) is caught by the
  // end chunk's count.
  auto dropped = SmallContainer();
  dropped.erase(dropped.begin() + 39, dropped.begin() + 55);
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(dropped); }),
                       "end chunk records 3 chunks but the file has 2"));

  // An end chunk with a wrong length.
  auto bad_end = HeaderOnly();
  AppendRawChunk(bad_end, Container::kEndTag, 0, {});
  EXPECT_TRUE(Contains(DataErrorMessage([&] { ParseSmall(bad_end); }),
                       "chunk #0 \"END\\x00\" at byte 20: end chunk has payload length 0, "
                       "expected 8"));
}

TEST(Container, WriteFileAndReadFileRoundTrip) {
  ScopedTempDir dir;
  const std::string path = dir.File("map.evtm");
  ContainerWriter w(kKind, 3);
  std::vector<uint8_t> big(1'000'000);
  for (size_t i = 0; i < big.size(); ++i) big[i] = static_cast<uint8_t>(i * 31);
  w.Add("BIG!", std::span<const uint8_t>(big));
  w.Add("TINY", std::vector<uint8_t>{42});
  w.WriteFile(path);
  EXPECT_EQ(ReadFileBytes(path, 1 << 24), w.Serialize());

  const Container c = Container::ReadFile(path, kKind, 3);
  EXPECT_EQ(c.source_name(), path);
  EXPECT_EQ(c.Get("TINY").payload[0], 42);
  EXPECT_EQ(c.Get("BIG!").payload.size(), big.size());
  EXPECT_THROW(Container::ReadFile(dir.File("missing.evtm"), kKind, 3), IoError);
  // The size limit applies before parsing.
  EXPECT_THROW(Container::ReadFile(path, kKind, 3, 1000), DataError);
}

}  // namespace
}  // namespace evermap
