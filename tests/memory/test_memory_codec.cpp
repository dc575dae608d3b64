// FeatureMemory persistence: round trip, and every truncation or invalid
// field is a DataError.
#include <gtest/gtest.h>

#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "evermap/memory/feature_memory.h"

namespace evermap::memory {
namespace {

FeatureMemory Sample() {
  FeatureMemory m(MemoryOptions{.stm_stages = 4, .ltm_stages = 6});
  m.SeedLongTerm(std::vector<FeatureId>{3, 1000000000000ull, 17});
  m.Update(std::vector<FeatureId>{3, 44, 45});
  m.Update(std::vector<FeatureId>{44, 9});
  return m;
}

std::vector<uint8_t> Encode(const FeatureMemory& m) {
  ByteWriter w;
  EncodeMemory(m, w);
  return w.Take();
}

FeatureMemory Decode(const std::vector<uint8_t>& bytes) {
  ByteReader r(bytes, "memory");
  FeatureMemory m = DecodeMemory(r);
  r.ExpectEnd();
  return m;
}

TEST(MemoryCodec, RoundTrip) {
  const FeatureMemory m = Sample();
  const FeatureMemory back = Decode(Encode(m));
  EXPECT_EQ(back, m);
  EXPECT_EQ(back.updates(), 2u);
  EXPECT_EQ(back.options(), m.options());
  EXPECT_EQ(Decode(Encode(FeatureMemory())), FeatureMemory());
}

TEST(MemoryCodec, EveryTruncationIsADataError) {
  const std::vector<uint8_t> bytes = Encode(Sample());
  for (size_t n = 0; n < bytes.size(); ++n) {
    SCOPED_TRACE(n);
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<ptrdiff_t>(n));
    EXPECT_THROW(Decode(cut), DataError);
  }
}

TEST(MemoryCodec, InvalidFieldsAreDataErrors) {
  const std::vector<uint8_t> good = Encode(Sample());
  auto with = [&](size_t at, uint8_t value) {
    std::vector<uint8_t> b = good;
    b[at] = value;
    return b;
  };
  EXPECT_THROW(Decode(with(0, 0)), DataError);    // n = 0
  EXPECT_THROW(Decode(with(1, 200)), DataError);  // r = 200 > kMaxStages
  // The last byte is the last entry's state: stage 0, then a stage past r.
  EXPECT_THROW(Decode(with(good.size() - 1, 0x80)), DataError);
  EXPECT_THROW(Decode(with(good.size() - 1, 0x80 | 7)), DataError);
  EXPECT_THROW(Decode(with(good.size() - 1, 5)), DataError);  // STM stage 5 > n = 4
  try {
    Decode(with(good.size() - 1, 0x80 | 7));
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("memory"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stage 7 outside 1..6"), std::string::npos) << e.what();
  }
}

TEST(MemoryCodec, FromEntriesRejectsUnsortedIdsAndBadStages) {
  const MemoryOptions o;
  EXPECT_THROW(FeatureMemory::FromEntries(o, {{5, {Store::kShortTerm, 1}}, {5, {Store::kShortTerm, 1}}}, 0),
               DataError);
  EXPECT_THROW(FeatureMemory::FromEntries(o, {{5, {Store::kShortTerm, 4}}}, 0), DataError);
  EXPECT_THROW(FeatureMemory::FromEntries(o, {{5, {Store::kLongTerm, 0}}}, 0), DataError);
  EXPECT_NO_THROW(FeatureMemory::FromEntries(o, {{5, {Store::kLongTerm, 7}}}, 0));
}

}  // namespace
}  // namespace evermap::memory
