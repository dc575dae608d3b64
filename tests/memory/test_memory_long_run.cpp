// 365 simulated days of a synthetic change stream at the level of feature
// identities: the memory keeps what persists, follows what changes, forgets
// what is gone, and never grows past what the recent views brought in.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "evermap/memory/feature_memory.h"

namespace evermap::memory {
namespace {

// Identity blocks of the synthetic world.
constexpr FeatureId kStatic = 0;          // 300 features, each seen on 95 % of days
constexpr FeatureId kWeekday = 1000;      // 100 features, seen Monday..Friday only
constexpr FeatureId kArrives = 2000;      // 50 features, seen every day from day 100
constexpr FeatureId kLeaves = 3000;       // 50 features, seen every day until day 199
constexpr FeatureId kTransient = 100000;  // 200 fresh features every day, never again

double Uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

std::vector<FeatureId> ViewOfDay(int day, std::mt19937_64& rng) {
  std::vector<FeatureId> view;
  for (FeatureId i = 0; i < 300; ++i) {
    if (Uniform(rng) < 0.95) view.push_back(kStatic + i);
  }
  if (day % 7 < 5) {
    for (FeatureId i = 0; i < 100; ++i) view.push_back(kWeekday + i);
  }
  for (FeatureId i = 0; i < 50; ++i) {
    if (day >= 100) view.push_back(kArrives + i);
    if (day < 200) view.push_back(kLeaves + i);
  }
  for (FeatureId i = 0; i < 200; ++i) view.push_back(kTransient + 200 * static_cast<FeatureId>(day) + i);
  return view;
}

size_t CountLtmIn(const FeatureMemory& m, FeatureId first, FeatureId count) {
  size_t n = 0;
  for (FeatureId id = first; id < first + count; ++id) {
    const auto s = m.Find(id);
    n += s && s->store == Store::kLongTerm;
  }
  return n;
}

TEST(MemoryLongRun, AYearOfChangeStaysBoundedAndTracksTheWorld) {
  std::mt19937_64 rng(20261102);
  FeatureMemory m;  // n = 3, r = 7
  std::vector<FeatureId> teach;
  for (FeatureId i = 0; i < 300; ++i) teach.push_back(kStatic + i);
  for (FeatureId i = 0; i < 50; ++i) teach.push_back(kLeaves + i);
  m.SeedLongTerm(teach);

  size_t max_size = 0;
  for (int day = 0; day < 365; ++day) {
    const size_t ltm_before = m.Count(Store::kLongTerm);
    const size_t stm_before = m.Count(Store::kShortTerm);
    const UpdateReport r = m.Update(ViewOfDay(day, rng));
    ASSERT_EQ(r.rehearsed + r.decayed + r.forgotten_ltm, ltm_before) << "day " << day;
    ASSERT_EQ(r.advanced + r.promoted + r.reset + r.forgotten_stm, stm_before) << "day " << day;
    ASSERT_EQ(m.size(), ltm_before + stm_before + r.added - r.forgotten()) << "day " << day;
    max_size = std::max(max_size, m.size());

    if (day == 99) {
      EXPECT_EQ(CountLtmIn(m, kArrives, 50), 0u);
    }
    // Seen every day from day 100: STM S1 on day 100, LTM after 3 more.
    if (day == 102) {
      EXPECT_EQ(CountLtmIn(m, kArrives, 50), 0u);
    }
    if (day == 103) {
      EXPECT_EQ(CountLtmIn(m, kArrives, 50), 50u);
    }
    // Last seen on day 199 (LTM S1): S7 on day 205, forgotten on day 206.
    if (day == 205) {
      EXPECT_EQ(CountLtmIn(m, kLeaves, 50), 50u);
    }
    if (day == 206) {
      for (FeatureId i = 0; i < 50; ++i) EXPECT_FALSE(m.Contains(kLeaves + i));
    }
  }
  // Everything that persists is in LTM; weekends do not make weekday
  // features forgettable (two misses < r).
  EXPECT_EQ(CountLtmIn(m, kStatic, 300), 300u);
  EXPECT_EQ(CountLtmIn(m, kWeekday, 100), 100u);
  EXPECT_EQ(CountLtmIn(m, kArrives, 50), 50u);
  // Transient features never reach LTM and leave STM the next day, so the
  // memory holds the persistent 450 plus at most one or two days of them.
  EXPECT_EQ(m.Count(Store::kLongTerm), 450u);
  EXPECT_LE(m.Count(Store::kShortTerm), 200u);
  EXPECT_LE(max_size, 300u + 100u + 50u + 50u + 200u);
}

}  // namespace
}  // namespace evermap::memory
