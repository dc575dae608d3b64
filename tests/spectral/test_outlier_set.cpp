#include "evermap/spectral/outlier_set.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"

namespace evermap::spectral {
namespace {

std::vector<uint8_t> RandomBits(size_t n, double p_change, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution change(p_change);
  std::vector<uint8_t> bits(n);
  uint8_t v = 0;
  for (auto& b : bits) b = v = change(rng) ? 1 - v : v;
  return bits;
}

OutlierSet RoundTrip(const OutlierSet& set, int64_t limit) {
  ByteWriter w;
  set.Serialize(w);
  ByteReader r(w.bytes(), "test");
  OutlierSet back = OutlierSet::Deserialize(r, limit);
  r.ExpectEnd();
  return back;
}

TEST(OutlierSet, EmptySetContainsNothing) {
  const OutlierSet set;
  EXPECT_TRUE(set.empty());
  EXPECT_FALSE(set.Contains(0));
  EXPECT_FALSE(set.Contains(-5));
  EXPECT_FALSE(set.FinalValue());
  EXPECT_EQ(set.CountInside(100), 0);
  EXPECT_EQ(RoundTrip(set, 0), set);
}

TEST(OutlierSet, ContainsIsTheParityOfBoundariesUpToI) {
  const auto bits = RandomBits(5000, 0.1, 1);
  const OutlierSet set = OutlierSet::FromErrorSignal(bits);
  int64_t inside = 0;
  for (size_t i = 0; i < bits.size(); ++i) {
    ASSERT_EQ(set.Contains(static_cast<int64_t>(i)), bits[i] != 0) << i;
    inside += bits[i];
  }
  EXPECT_EQ(set.CountInside(static_cast<int64_t>(bits.size())), inside);
  EXPECT_EQ(set.Contains(1 << 20), set.FinalValue());
}

TEST(OutlierSet, BoundariesAreWhereTheSignalChanges) {
  const std::vector<uint8_t> bits = {1, 1, 0, 0, 1, 0, 0, 0, 1, 1};
  const OutlierSet set = OutlierSet::FromErrorSignal(bits);
  EXPECT_EQ(std::vector<int64_t>(set.boundaries().begin(), set.boundaries().end()),
            (std::vector<int64_t>{0, 2, 4, 5, 8}));
}

TEST(OutlierSet, SymmetricDifferenceIsTheXorOfTheSignals) {
  const auto a = RandomBits(3000, 0.05, 2), b = RandomBits(3000, 0.2, 3);
  std::vector<uint8_t> x(a.size());
  for (size_t i = 0; i < a.size(); ++i) x[i] = a[i] ^ b[i];
  const auto sa = OutlierSet::FromErrorSignal(a), sb = OutlierSet::FromErrorSignal(b);
  EXPECT_EQ(OutlierSet(OutlierSet::SymmetricDifference(sa.boundaries(), sb.boundaries())),
            OutlierSet::FromErrorSignal(x));
}

TEST(OutlierSet, AppendValueAddsABoundaryOnlyOnChange) {
  OutlierSet set;
  set.AppendValue(0, false);
  set.AppendValue(3, true);
  set.AppendValue(4, true);
  set.AppendValue(9, false);
  EXPECT_EQ(set.size(), 2u);
  EXPECT_TRUE(set.Contains(3) && set.Contains(8));
  EXPECT_FALSE(set.Contains(9));
  EXPECT_THROW(set.AppendValue(9, true), std::invalid_argument);
  EXPECT_THROW(set.AppendBoundary(2), std::invalid_argument);
  EXPECT_THROW(OutlierSet(std::vector<int64_t>{3, 3}), std::invalid_argument);
  EXPECT_THROW(OutlierSet(std::vector<int64_t>{-1}), std::invalid_argument);
}

TEST(OutlierSet, DeltaVarintRoundTripIsCompact) {
  const auto bits = RandomBits(200000, 0.002, 4);
  const OutlierSet set = OutlierSet::FromErrorSignal(bits);
  ByteWriter w;
  set.Serialize(w);
  // Mean gap ~500 samples: two bytes per boundary, plus the count.
  EXPECT_LE(w.size(), 2 * set.size() + 3);
  EXPECT_EQ(RoundTrip(set, 200000), set);
  // Exact encoding of a small set: count 3, then 5, 0 (6 = 5+1), 9 (16 = 6+1+9).
  ByteWriter small;
  OutlierSet(std::vector<int64_t>{5, 6, 16}).Serialize(small);
  EXPECT_EQ(std::vector<uint8_t>(small.bytes().begin(), small.bytes().end()),
            (std::vector<uint8_t>{3, 5, 0, 9}));
}

TEST(OutlierSet, DeserializeRejectsHostileInput) {
  auto load = [](std::vector<uint8_t> bytes, int64_t limit) {
    ByteReader r(bytes, "hostile");
    return OutlierSet::Deserialize(r, limit);
  };
  EXPECT_NO_THROW(load({3, 5, 0, 9}, 17));
  EXPECT_THROW(load({3, 5, 0, 9}, 16), DataError);       // 16 is not < 16
  EXPECT_THROW(load({3, 5, 0}, 100), DataError);         // truncated
  EXPECT_THROW(load({0xff, 0xff, 0x7f}, 1 << 30), DataError);  // count beyond the bytes
  EXPECT_THROW(load({2, 0, 0}, 1), DataError);           // more boundaries than samples
  EXPECT_THROW(load({1, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x01}, 10), DataError);
  EXPECT_THROW(load({1, 0x80, 0x00}, 1000), DataError);  // non-canonical varint
}

}  // namespace
}  // namespace evermap::spectral
