#include "evermap/vision/matching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"

namespace evermap::vision {
namespace {

using Row = std::array<uint8_t, 32>;

// A row with the first `bits` bits set (distance `bits` from the zero row).
Row WithBits(int bits, int offset = 0) {
  Row r{};
  for (int b = offset; b < offset + bits; ++b) r[static_cast<size_t>(b / 8)] |= uint8_t(1u << (b % 8));
  return r;
}

DescriptorMatrix Binary(const std::vector<Row>& rows) {
  DescriptorMatrix m(DescriptorKind::kBinary, 32);
  for (const Row& r : rows) m.AppendBinary(r);
  return m;
}

DescriptorMatrix RandomBinary(size_t n, int dims, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  DescriptorMatrix m(DescriptorKind::kBinary, dims);
  std::vector<uint8_t> row(static_cast<size_t>(dims));
  for (size_t i = 0; i < n; ++i) {
    for (uint8_t& b : row) b = static_cast<uint8_t>(byte(rng));
    m.AppendBinary(row);
  }
  return m;
}

MatchOptions Options(double ratio, bool mutual, int max_distance = 256) {
  MatchOptions o;
  o.ratio = ratio;
  o.mutual = mutual;
  o.max_hamming_distance = max_distance;
  return o;
}

TEST(Hamming, KernelsAgreeWithBitCount) {
  for (int dims : {32, 61, 7}) {
    const DescriptorMatrix a = RandomBinary(50, dims, 1);
    const DescriptorMatrix b = RandomBinary(60, dims, 2);
    for (size_t i = 0; i < a.rows(); ++i) {
      int best = 1 << 30, best_j = -1;
      for (size_t j = 0; j < b.rows(); ++j) {
        int slow = 0;
        for (int k = 0; k < dims; ++k) {
          slow += __builtin_popcount(a.BinaryRow(i)[static_cast<size_t>(k)] ^ b.BinaryRow(j)[static_cast<size_t>(k)]);
        }
        ASSERT_EQ(HammingDistance(a.BinaryRow(i), b.BinaryRow(j)), slow);
        if (slow < best) {
          best = slow;
          best_j = static_cast<int>(j);
        }
      }
      // The matcher (no ratio, no mutual) finds the brute-force nearest row.
      const auto m = MatchDescriptors(a, b, Options(1.0, false));
      ASSERT_EQ(m.size(), a.rows());
      EXPECT_EQ(static_cast<int>(m[i].train), best_j);
      EXPECT_EQ(m[i].distance, best);
    }
  }
}

TEST(Matching, IdenticalSetsMatchThemselves) {
  const DescriptorMatrix a = RandomBinary(300, 32, 7);
  const auto m = MatchDescriptors(a, a, MatchOptions{});
  ASSERT_EQ(m.size(), 300u);
  for (size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i].query, i);
    EXPECT_EQ(m[i].train, i);
    EXPECT_EQ(m[i].distance, 0.0f);
  }
}

TEST(Matching, RatioTest) {
  // Query 0 (zero row): nearest train at 10 bits, second at 12 -> 10/12 = 0.83.
  const DescriptorMatrix q = Binary({WithBits(0)});
  const DescriptorMatrix t = Binary({WithBits(12, 100), WithBits(10)});
  EXPECT_TRUE(MatchDescriptors(q, t, Options(0.8, false)).empty());
  const auto m = MatchDescriptors(q, t, Options(0.9, false));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].train, 1u);
  EXPECT_EQ(m[0].distance, 10.0f);
  // The test is strict: best == ratio * second fails (10 vs 12.5 at 0.8).
  const DescriptorMatrix t2 = Binary({WithBits(10), WithBits(12, 100), WithBits(13, 200)});
  const DescriptorMatrix q2 = Binary({WithBits(0)});
  EXPECT_EQ(MatchDescriptors(q2, t2, Options(10.0 / 12.0 + 1e-9, false)).size(), 1u);
  EXPECT_TRUE(MatchDescriptors(q2, t2, Options(10.0 / 12.0, false)).empty());
  // Two equally near rows are ambiguous under any ratio < 1.
  const DescriptorMatrix tie = Binary({WithBits(5), WithBits(5, 100)});
  EXPECT_TRUE(MatchDescriptors(q, tie, Options(0.99, false)).empty());
  EXPECT_EQ(MatchDescriptors(q, tie, Options(1.0, false)).size(), 1u);
}

TEST(Matching, MutualCheck) {
  // Both queries are nearest to train 0; train 0 is nearest to query 1.
  const DescriptorMatrix q = Binary({WithBits(20), WithBits(4)});
  const DescriptorMatrix t = Binary({WithBits(0), WithBits(120, 120)});
  const auto loose = MatchDescriptors(q, t, Options(1.0, false));
  ASSERT_EQ(loose.size(), 2u);
  EXPECT_EQ(loose[0].train, 0u);
  EXPECT_EQ(loose[1].train, 0u);
  const auto mutual = MatchDescriptors(q, t, Options(1.0, true));
  ASSERT_EQ(mutual.size(), 1u);
  EXPECT_EQ(mutual[0], (Match{1, 0, 4.0f}));
}

TEST(Matching, MaxHammingDistance) {
  // q0-t0: 30 bits, q0-t1: 40; q1 is at least 86 bits from both.
  const DescriptorMatrix q = Binary({WithBits(0), WithBits(56, 200)});
  const DescriptorMatrix t = Binary({WithBits(30), WithBits(40, 160)});
  EXPECT_EQ(MatchDescriptors(q, t, Options(1.0, false, 30)).size(), 1u);
  EXPECT_EQ(MatchDescriptors(q, t, Options(1.0, false, 29)).size(), 0u);
}

TEST(Matching, FloatDescriptorsUseL2) {
  DescriptorMatrix q(DescriptorKind::kFloat, 3), t(DescriptorKind::kFloat, 3);
  q.AppendFloat(std::array<float, 3>{0, 0, 0});
  t.AppendFloat(std::array<float, 3>{3, 4, 0});  // distance 5
  t.AppendFloat(std::array<float, 3>{0, 0, 7});  // distance 7: 5/7 = 0.714
  const auto m = MatchDescriptors(q, t, Options(0.75, true));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].train, 0u);
  EXPECT_FLOAT_EQ(m[0].distance, 5.0f);
  EXPECT_TRUE(MatchDescriptors(q, t, Options(0.7, true)).empty());
}

TEST(Matching, EmptyAndIncompatible) {
  const DescriptorMatrix a = RandomBinary(5, 32, 3);
  EXPECT_TRUE(MatchDescriptors(a, DescriptorMatrix(), MatchOptions{}).empty());
  EXPECT_TRUE(MatchDescriptors(DescriptorMatrix(), a, MatchOptions{}).empty());
  EXPECT_THROW(MatchDescriptors(a, RandomBinary(5, 61, 3), MatchOptions{}), DataError);
  EXPECT_THROW(MatchDescriptors(a, DescriptorMatrix(DescriptorKind::kFloat, 32), MatchOptions{}),
               DataError);
  // A single train row: no second best, the ratio test is skipped.
  EXPECT_EQ(MatchDescriptors(a, RandomBinary(1, 32, 4), Options(0.5, false)).size(), 5u);
}

TEST(Matching, OneQueryAgainstManyViews) {
  // View k holds 10 * k rows copied from the query plus random rows.
  const DescriptorMatrix query = RandomBinary(100, 32, 11);
  std::vector<DescriptorMatrix> views;
  for (int k = 0; k < 6; ++k) {
    DescriptorMatrix v = RandomBinary(50, 32, 100 + static_cast<uint32_t>(k));
    DescriptorMatrix mixed(DescriptorKind::kBinary, 32);
    for (size_t i = 0; i < v.rows(); ++i) mixed.AppendBinary(v.BinaryRow(i));
    for (int i = 0; i < 10 * k; ++i) mixed.AppendBinary(query.BinaryRow(static_cast<size_t>(3 * i % 100)));
    views.push_back(std::move(mixed));
  }
  std::vector<const DescriptorMatrix*> ptrs;
  for (const auto& v : views) ptrs.push_back(&v);
  // Random 256-bit rows are ~128 bits apart, copies 0: only copies pass 64 bits.
  const auto results = MatchAgainstViews(query, ptrs, MatchOptions{});
  ASSERT_EQ(results.size(), views.size());
  for (size_t k = 0; k < results.size(); ++k) {
    EXPECT_EQ(results[k].view_index, k);
    EXPECT_EQ(results[k].matches.size(), 10 * k) << "view " << k;
    for (const Match& m : results[k].matches) EXPECT_EQ(m.distance, 0.0f);
    // Same answer as matching that view alone.
    EXPECT_EQ(results[k].matches, MatchDescriptors(query, views[k], MatchOptions{}));
  }
  const DescriptorMatrix other = RandomBinary(3, 61, 5);
  ptrs.push_back(&other);
  EXPECT_THROW(MatchAgainstViews(query, ptrs, MatchOptions{}), DataError);
}

TEST(MatchOptions, FromConfigAndValidate) {
  const auto ini = config::IniFile::FromString("[m]\nratio = 0.7\nmutual = false\n"
                                               "max_hamming_distance = 50\n",
                                               "test.ini");
  const auto o = config::LoadOptions<MatchOptions>(ini.Section("m"));
  EXPECT_DOUBLE_EQ(o.ratio, 0.7);
  EXPECT_FALSE(o.mutual);
  EXPECT_EQ(o.max_hamming_distance, 50);
  const auto bad = config::IniFile::FromString("[m]\nratio = 1.5\n", "bad.ini");
  EXPECT_THROW(config::LoadOptions<MatchOptions>(bad.Section("m")), ConfigError);
  MatchOptions code;
  code.ratio = 0;
  EXPECT_TRUE(code.Validate().has_value());
  EXPECT_THROW(MatchDescriptors(DescriptorMatrix(), DescriptorMatrix(), code), ConfigError);
}

// Reference matcher written the obvious way, for comparing the kernels.
std::vector<Match> NaiveMatch(const DescriptorMatrix& q, const DescriptorMatrix& t,
                              const MatchOptions& o) {
  std::vector<int> col_best(t.rows(), 1 << 30), col_arg(t.rows(), -1);
  std::vector<int> d(q.rows() * t.rows());
  for (size_t i = 0; i < q.rows(); ++i) {
    for (size_t j = 0; j < t.rows(); ++j) {
      d[i * t.rows() + j] = HammingDistance(q.BinaryRow(i), t.BinaryRow(j));
      if (d[i * t.rows() + j] < col_best[j]) {
        col_best[j] = d[i * t.rows() + j];
        col_arg[j] = static_cast<int>(i);
      }
    }
  }
  std::vector<Match> out;
  for (size_t i = 0; i < q.rows(); ++i) {
    int b1 = 1 << 30, b2 = 1 << 30, j1 = -1;
    for (size_t j = 0; j < t.rows(); ++j) {
      const int x = d[i * t.rows() + j];
      if (x < b1) {
        b2 = b1;
        b1 = x;
        j1 = static_cast<int>(j);
      } else if (x < b2) {
        b2 = x;
      }
    }
    if (b1 > o.max_hamming_distance) continue;
    if (o.ratio < 1 && t.rows() >= 2 && !(b1 < o.ratio * b2)) continue;
    if (o.mutual && col_arg[static_cast<size_t>(j1)] != static_cast<int>(i)) continue;
    out.push_back({static_cast<uint32_t>(i), static_cast<uint32_t>(j1), static_cast<float>(b1)});
  }
  return out;
}

// Correlated descriptors (noisy copies) so that ratio, mutual and ties all
// occur; sizes not multiples of 8 exercise the AVX-512 tail.
TEST(Matching, AllKernelsEqualTheReference) {
  std::mt19937 rng(2024);
  const DescriptorMatrix base = RandomBinary(150, 32, 77);
  auto noisy = [&](size_t n, int flips) {
    DescriptorMatrix m(DescriptorKind::kBinary, 32);
    for (size_t i = 0; i < n; ++i) {
      std::array<uint8_t, 32> row;
      const auto src = base.BinaryRow(rng() % base.rows());
      std::copy(src.begin(), src.end(), row.begin());
      for (int f = 0; f < flips; ++f) row[rng() % 32] ^= static_cast<uint8_t>(1u << (rng() % 8));
      m.AppendBinary(row);
    }
    return m;
  };
  for (auto [nq, nt] : {std::pair<size_t, size_t>{201, 203}, {1, 1}, {9, 7}, {64, 8}, {300, 1000}}) {
    const DescriptorMatrix q = noisy(nq, 6), t = noisy(nt, 6);
    for (const MatchOptions& base_options :
         {Options(0.8, true, 64), Options(1.0, false, 256), Options(0.9, false, 40)}) {
      const auto expected = NaiveMatch(q, t, base_options);
      for (HammingKernel k : {HammingKernel::kAuto, HammingKernel::kPortable, HammingKernel::kPopcnt,
                              HammingKernel::kAvx512}) {
        if (!HammingKernelAvailable(k)) continue;
        MatchOptions o = base_options;
        o.hamming_kernel = k;
        EXPECT_EQ(MatchDescriptors(q, t, o), expected)
            << "kernel " << static_cast<int>(k) << " sizes " << nq << " x " << nt;
      }
    }
  }
}

}  // namespace
}  // namespace evermap::vision
