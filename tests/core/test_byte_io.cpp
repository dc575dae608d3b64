#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/crc32.h"
#include "evermap/core/error.h"
#include "error_messages.h"

namespace evermap {
namespace {

using evermap::testing::DataErrorMessage;

std::vector<uint8_t> EncodeVarU64(uint64_t v) {
  ByteWriter w;
  w.VarU64(v);
  return w.Take();
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  EXPECT_EQ(Crc32(std::string_view("123456789")), 0xCBF43926u);
  EXPECT_EQ(Crc32(std::string_view("")), 0u);
  EXPECT_EQ(Crc32(std::span<const uint8_t>(), 0x12345678u), 0x12345678u);
  // Incremental use equals one pass.
  EXPECT_EQ(Crc32(std::string_view("6789"), Crc32(std::string_view("12345"))), 0xCBF43926u);
}

TEST(ByteIo, FixedWidthRoundTripIsLittleEndian) {
  ByteWriter w;
  w.U8(0xAB);
  w.U16(0x1234);
  w.U32(0xDEADBEEF);
  w.U64(0x0102030405060708ull);
  w.I32(-2);
  w.I64(std::numeric_limits<int64_t>::min());
  w.F32(1.5f);
  w.F64(-0.1);
  w.Bool(true);
  w.Bool(false);
  ASSERT_EQ(w.size(), 1u + 2 + 4 + 8 + 4 + 8 + 4 + 8 + 1 + 1);
  const std::vector<uint8_t> bytes = w.Take();
  EXPECT_EQ(w.size(), 0u);
  EXPECT_EQ(bytes[1], 0x34);
  EXPECT_EQ(bytes[2], 0x12);
  EXPECT_EQ(bytes[3], 0xEF);
  EXPECT_EQ(bytes[7], 0x08);
  EXPECT_EQ(bytes[14], 0x01);

  ByteReader r(bytes, "test");
  EXPECT_EQ(r.U8(), 0xAB);
  EXPECT_EQ(r.U16(), 0x1234);
  EXPECT_EQ(r.U32(), 0xDEADBEEFu);
  EXPECT_EQ(r.U64(), 0x0102030405060708ull);
  EXPECT_EQ(r.I32(), -2);
  EXPECT_EQ(r.I64(), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(r.F32(), 1.5f);
  EXPECT_EQ(r.F64(), -0.1);
  EXPECT_TRUE(r.Bool());
  EXPECT_FALSE(r.Bool());
  EXPECT_TRUE(r.AtEnd());
  EXPECT_NO_THROW(r.ExpectEnd());
}

TEST(ByteIo, FloatBitPatternsArePreserved) {
  const double values[] = {0.0, -0.0, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::quiet_NaN()};
  ByteWriter w;
  for (double v : values) w.F64(v);
  const auto bytes = w.Take();
  ByteReader r(bytes, "floats");
  for (double v : values) {
    const double got = r.F64();
    EXPECT_EQ(std::bit_cast<uint64_t>(got), std::bit_cast<uint64_t>(v));
  }
  EXPECT_TRUE(std::signbit(values[1]));
}

TEST(ByteIo, VarU64EdgeValuesRoundTripWithExpectedLengths) {
  const struct {
    uint64_t value;
    size_t bytes;
  } cases[] = {{0, 1},
               {1, 1},
               {127, 1},
               {128, 2},
               {16383, 2},
               {16384, 3},
               {uint64_t{1} << 32, 5},
               {(uint64_t{1} << 63) - 1, 9},
               {uint64_t{1} << 63, 10},
               {std::numeric_limits<uint64_t>::max(), 10}};
  for (const auto& c : cases) {
    const auto bytes = EncodeVarU64(c.value);
    EXPECT_EQ(bytes.size(), c.bytes) << c.value;
    ByteReader r(bytes, "varint");
    EXPECT_EQ(r.VarU64(), c.value);
    EXPECT_TRUE(r.AtEnd());
  }
  EXPECT_EQ(EncodeVarU64(300), (std::vector<uint8_t>{0xAC, 0x02}));
  EXPECT_EQ(EncodeVarU64(std::numeric_limits<uint64_t>::max()),
            (std::vector<uint8_t>{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01}));
}

TEST(ByteIo, ZigZagMapsSmallMagnitudesToSmallCodes) {
  EXPECT_EQ(ZigZagEncode(0), 0u);
  EXPECT_EQ(ZigZagEncode(-1), 1u);
  EXPECT_EQ(ZigZagEncode(1), 2u);
  EXPECT_EQ(ZigZagEncode(-2), 3u);
  EXPECT_EQ(ZigZagEncode(std::numeric_limits<int64_t>::max()),
            std::numeric_limits<uint64_t>::max() - 1);
  EXPECT_EQ(ZigZagEncode(std::numeric_limits<int64_t>::min()),
            std::numeric_limits<uint64_t>::max());

  const int64_t values[] = {0,
                            -1,
                            1,
                            -64,
                            63,
                            -65,
                            64,
                            1000000,
                            -1000000,
                            std::numeric_limits<int64_t>::max(),
                            std::numeric_limits<int64_t>::min()};
  ByteWriter w;
  for (int64_t v : values) w.VarI64(v);
  const auto bytes = w.Take();
  ByteReader r(bytes, "zigzag");
  for (int64_t v : values) EXPECT_EQ(r.VarI64(), v);
  r.ExpectEnd();
  EXPECT_EQ(EncodeVarU64(ZigZagEncode(-64)).size(), 1u);
}

TEST(ByteIo, StringsBytesAndArraysRoundTrip) {
  const std::string with_nul("a\0b", 3);
  const std::vector<double> doubles = {1.0, -2.5, 1e300};
  const std::vector<float> floats = {0.25f, -8.0f};
  const std::vector<uint8_t> raw = {9, 8, 7};
  ByteWriter w(64);
  w.String("");
  w.String("hello");
  w.String(with_nul);
  w.Bytes(raw);
  w.F64Array(doubles);
  w.F32Array(floats);
  w.F64Vector(doubles);
  w.F64Vector({});
  const auto bytes = w.Take();

  ByteReader r(bytes, "strings");
  EXPECT_EQ(r.String(0), "");
  EXPECT_EQ(r.String(100), "hello");
  EXPECT_EQ(r.String(3), with_nul);
  const auto view = r.Bytes(3);
  EXPECT_EQ(std::vector<uint8_t>(view.begin(), view.end()), raw);
  std::vector<double> d(3);
  r.F64Array(d);
  EXPECT_EQ(d, doubles);
  std::vector<float> f(2);
  r.F32Array(f);
  EXPECT_EQ(f, floats);
  EXPECT_EQ(r.F64Vector("weights"), doubles);
  EXPECT_TRUE(r.F64Vector("weights").empty());
  r.ExpectEnd();
}

TEST(ByteIo, EveryTruncationNamesContextOffsetAndNeed) {
  // Each read of a type, given one byte too few, reports where and what.
  const struct {
    const char* what;
    size_t width;
    std::function<void(ByteReader&)> read;
  } cases[] = {
      {"u8", 1, [](ByteReader& r) { r.U8(); }},   {"u16", 2, [](ByteReader& r) { r.U16(); }},
      {"u32", 4, [](ByteReader& r) { r.U32(); }}, {"u64", 8, [](ByteReader& r) { r.U64(); }},
      {"i32", 4, [](ByteReader& r) { r.I32(); }}, {"i64", 8, [](ByteReader& r) { r.I64(); }},
      {"f32", 4, [](ByteReader& r) { r.F32(); }}, {"f64", 8, [](ByteReader& r) { r.F64(); }},
      {"u8", 1, [](ByteReader& r) { r.Bool(); }},
  };
  const std::vector<uint8_t> data(20, 0);
  for (const auto& c : cases) {
    // 5 bytes consumed, width-1 left.
    const std::span<const uint8_t> span(data.data(), 5 + c.width - 1);
    ByteReader r(span, "model.frem chunk \"STAT\"");
    r.Skip(5);
    const std::string msg = DataErrorMessage([&] { c.read(r); });
    const std::string expected = "model.frem chunk \"STAT\": truncated at byte 5: need " +
                                 std::to_string(c.width) +
                                 (c.width == 1 ? " byte for " : " bytes for ") + c.what + ", " +
                                 std::to_string(c.width - 1) + " remain";
    EXPECT_EQ(msg, expected);
    EXPECT_EQ(r.offset(), 5u) << "a failed read must not advance";
  }
}

TEST(ByteIo, TruncatedCompositesAreRejected) {
  ByteWriter w;
  w.String("hello world");
  w.VarU64(uint64_t{1} << 40);
  w.F64Vector(std::vector<double>{1, 2, 3});
  const auto full = w.Take();
  // Every strict prefix of the encoding fails to decode as a DataError.
  for (size_t n = 0; n < full.size(); ++n) {
    const std::span<const uint8_t> prefix(full.data(), n);
    const std::string msg = DataErrorMessage([&] {
      ByteReader r(prefix, "ctx");
      r.String(100);
      r.VarU64();
      r.F64Vector("values");
    });
    EXPECT_EQ(msg.rfind("ctx: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("at byte"), std::string::npos) << msg;
  }
  // The base offset shifts reported positions.
  const std::vector<uint8_t> three = {1, 2, 3};
  ByteReader r(three, "file.bin chunk #0", 1000);
  EXPECT_EQ(DataErrorMessage([&] { r.F64(); }),
            "file.bin chunk #0: truncated at byte 1000: need 8 bytes for f64, 3 remain");
  // A truncated varint reports where it started.
  const std::vector<uint8_t> open = {0x01, 0x80, 0x80};
  ByteReader v(open, "ctx");
  v.U8();
  EXPECT_EQ(DataErrorMessage([&] { v.VarU64(); }),
            "ctx: truncated at byte 1: need at least 3 bytes for varint, 2 remain");
}

TEST(ByteIo, OverlongAndNonCanonicalVarintsAreRejected) {
  // 11 bytes: continuation bit still set on the 10th.
  std::vector<uint8_t> eleven(10, 0xFF);
  eleven.push_back(0x01);
  EXPECT_NE(DataErrorMessage([&] { ByteReader(eleven, "ctx").VarU64(); }).find("invalid varint"),
            std::string::npos);
  // 10 bytes whose last carries more than bit 63: overflow.
  std::vector<uint8_t> overflow(9, 0xFF);
  overflow.push_back(0x02);
  const std::string msg = DataErrorMessage([&] { ByteReader(overflow, "ctx").VarU64(); });
  EXPECT_EQ(msg, "ctx: at byte 0: invalid varint: longer than 10 bytes or larger than 2^64-1");
  // Zero padding: 0 encoded as 80 00, 1 as 81 80 00.
  const std::vector<uint8_t> padded0 = {0x80, 0x00};
  const std::vector<uint8_t> padded1 = {0x81, 0x80, 0x00};
  EXPECT_NE(DataErrorMessage([&] { ByteReader(padded0, "ctx").VarU64(); }).find("non-canonical"),
            std::string::npos);
  EXPECT_NE(DataErrorMessage([&] { ByteReader(padded1, "ctx").VarU64(); }).find("non-canonical"),
            std::string::npos);
}

TEST(ByteIo, ReadCountRejectsCountsThatCannotFit) {
  ByteWriter w;
  w.VarU64(uint64_t{1} << 60);  // a hostile count
  w.U64(0);                     // only 8 bytes follow
  const auto bytes = w.Take();
  {
    ByteReader r(bytes, "map.evtm chunk #1 \"CELL\"");
    const std::string msg = DataErrorMessage([&] { r.ReadCount(8, "cells"); });
    EXPECT_EQ(msg,
              "map.evtm chunk #1 \"CELL\": at byte 0: count of 1152921504606846976 cells needs "
              "at least 8 bytes each, but only 8 bytes remain");
  }
  {
    // Zero bytes per element is treated as one: still bounded.
    ByteReader r(bytes, "ctx");
    EXPECT_THROW(r.ReadCount(0, "things"), DataError);
  }
  {
    // A per-element size that would overflow count * size.
    ByteWriter w2;
    w2.VarU64(3);
    const auto b2 = w2.Take();
    ByteReader r(b2, "ctx");
    EXPECT_THROW(r.ReadCount(std::numeric_limits<uint64_t>::max() / 2, "blobs"), DataError);
  }
  {
    // Counts that fit exactly are accepted.
    ByteWriter w3;
    w3.VarU64(2);
    w3.U32(1);
    w3.U32(2);
    const auto b3 = w3.Take();
    ByteReader r(b3, "ctx");
    EXPECT_EQ(r.ReadCount(4, "ids"), 2u);
    ByteReader r2(b3, "ctx");
    EXPECT_THROW(r2.ReadCount(5, "ids"), DataError);
  }
  {
    // F64Vector goes through ReadCount: a huge count never allocates.
    ByteWriter w4;
    w4.VarU64(std::numeric_limits<uint64_t>::max());
    const auto b4 = w4.Take();
    ByteReader r(b4, "ctx");
    EXPECT_NE(DataErrorMessage([&] { r.F64Vector("weights"); }).find("weights"), std::string::npos);
  }
}

TEST(ByteIo, StringLengthIsBoundedByMaxAndRemaining) {
  ByteWriter w;
  w.String("toolong");
  const auto bytes = w.Take();
  ByteReader r(bytes, "ctx");
  EXPECT_EQ(DataErrorMessage([&] { r.String(3); }),
            "ctx: at byte 0: string length 7 exceeds the maximum of 3");
  ByteWriter h;
  h.VarU64(uint64_t{1} << 62);
  const auto huge = h.Take();
  ByteReader hr(huge, "ctx");
  const std::string msg =
      DataErrorMessage([&] { hr.String(std::numeric_limits<uint64_t>::max()); });
  EXPECT_NE(msg.find("truncated at byte 9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("for string"), std::string::npos) << msg;
}

TEST(ByteIo, BoolTrailingDataAndFail) {
  const std::vector<uint8_t> two = {2};
  ByteReader b(two, "ctx");
  EXPECT_EQ(DataErrorMessage([&] { b.Bool(); }),
            "ctx: at byte 0: expected a bool (0 or 1), found 2");

  const std::vector<uint8_t> data = {1, 2, 3, 4};
  ByteReader r(data, "ctx", 10);
  r.U8();
  EXPECT_EQ(r.remaining(), 3u);
  EXPECT_EQ(DataErrorMessage([&] { r.ExpectEnd(); }),
            "ctx: at byte 11: unexpected trailing data: 3 bytes left after the expected end");
  EXPECT_EQ(DataErrorMessage([&] { r.Fail("bad mode 7, expected 0..3"); }),
            "ctx: at byte 11: bad mode 7, expected 0..3");
  EXPECT_THROW(r.Skip(4), DataError);
  r.Skip(3);
  EXPECT_NO_THROW(r.ExpectEnd());
}

TEST(ByteIo, WriterGrowthKeepsContentExact) {
  // Small writes (in-place), bulk writes (direct append) and reservations
  // interleaved must produce exactly the concatenation.
  std::vector<uint8_t> expected;
  ByteWriter w(3);
  std::vector<uint8_t> bulk(10000);
  for (size_t i = 0; i < bulk.size(); ++i) bulk[i] = static_cast<uint8_t>(i * 7 + 1);
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < 300; ++i) {
      w.U16(static_cast<uint16_t>(i));
      expected.push_back(static_cast<uint8_t>(i));
      expected.push_back(static_cast<uint8_t>(i >> 8));
    }
    w.Bytes(bulk);
    expected.insert(expected.end(), bulk.begin(), bulk.end());
    w.Reserve(static_cast<size_t>(round) * 1000);
    w.VarU64(300);
    expected.push_back(0xAC);
    expected.push_back(0x02);
    ASSERT_EQ(w.size(), expected.size());
  }
  EXPECT_TRUE(std::equal(w.bytes().begin(), w.bytes().end(), expected.begin(), expected.end()));
  EXPECT_EQ(w.Take(), expected);
  EXPECT_EQ(w.size(), 0u);
  EXPECT_TRUE(w.bytes().empty());

  // Clear() reuses the memory; old bytes never reappear.
  ByteWriter c;
  c.Bytes(bulk);
  c.Clear();
  EXPECT_TRUE(c.empty());
  c.U8(5);
  EXPECT_EQ(c.Take(), std::vector<uint8_t>{5});
}

TEST(ByteIo, EmptyInputAndWriterReuse) {
  ByteReader r(std::span<const uint8_t>(), "empty");
  EXPECT_TRUE(r.AtEnd());
  EXPECT_THROW(r.U8(), DataError);
  EXPECT_THROW(r.VarU64(), DataError);
  EXPECT_EQ(r.Bytes(0).size(), 0u);
  std::vector<double> none;
  r.F64Array(none);
  r.ExpectEnd();

  ByteWriter w;
  w.Reserve(10);
  w.U32(7);
  auto first = w.Take();
  EXPECT_TRUE(w.empty());
  w.U8(1);
  EXPECT_EQ(first.size(), 4u);
  EXPECT_EQ(w.size(), 1u);
}

}  // namespace
}  // namespace evermap
