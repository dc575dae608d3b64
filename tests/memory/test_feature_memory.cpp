// Every transition of the STM/LTM stage machine, with the paper's defaults
// (n = 3, r = 7) and with other stage counts.
#include <gtest/gtest.h>

#include <vector>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/memory/feature_memory.h"

namespace evermap::memory {
namespace {

FeatureState Stm(int stage) { return {Store::kShortTerm, static_cast<uint8_t>(stage)}; }
FeatureState Ltm(int stage) { return {Store::kLongTerm, static_cast<uint8_t>(stage)}; }

TEST(FeatureMemory, NewFeatureEntersStmAtS1) {
  FeatureMemory m;
  const UpdateReport r = m.Update(std::vector<FeatureId>{5, 9});
  EXPECT_EQ(r.added, 2u);
  EXPECT_EQ(m.Find(5), Stm(1));
  EXPECT_EQ(m.Find(9), Stm(1));
  EXPECT_EQ(m.Count(Store::kShortTerm), 2u);
  EXPECT_EQ(m.Count(Store::kLongTerm), 0u);
  EXPECT_EQ(m.updates(), 1u);
}

TEST(FeatureMemory, DetectionAdvancesThroughStmAndPromotesAfterSn) {
  FeatureMemory m;  // n = 3
  const std::vector<FeatureId> view = {1};
  m.Update(view);
  EXPECT_EQ(m.Find(1), Stm(1));
  EXPECT_EQ(m.Update(view).advanced, 1u);
  EXPECT_EQ(m.Find(1), Stm(2));
  m.Update(view);
  EXPECT_EQ(m.Find(1), Stm(3));
  const UpdateReport r = m.Update(view);  // detected at S3 = Sn
  EXPECT_EQ(r.promoted, 1u);
  EXPECT_EQ(m.Find(1), Ltm(1));
}

TEST(FeatureMemory, StmMissResetsToS1ThenForgets) {
  FeatureMemory m;
  m.Update(std::vector<FeatureId>{1});
  m.Update(std::vector<FeatureId>{1});
  ASSERT_EQ(m.Find(1), Stm(2));
  UpdateReport r = m.Update({});
  EXPECT_EQ(r.reset, 1u);
  EXPECT_EQ(m.Find(1), Stm(1));
  r = m.Update({});
  EXPECT_EQ(r.forgotten_stm, 1u);
  EXPECT_EQ(r.forgotten_ids, std::vector<FeatureId>{1});
  EXPECT_FALSE(m.Contains(1));
}

TEST(FeatureMemory, LtmDecaysStageByStageAndIsForgottenPastSr) {
  FeatureMemory m;  // r = 7
  m.SeedLongTerm(std::vector<FeatureId>{4});
  for (int stage = 2; stage <= 7; ++stage) {
    EXPECT_EQ(m.Update({}).decayed, 1u);
    EXPECT_EQ(m.Find(4), Ltm(stage));
  }
  const UpdateReport r = m.Update({});  // missed at S7 = Sr
  EXPECT_EQ(r.forgotten_ltm, 1u);
  EXPECT_EQ(r.forgotten_ids, std::vector<FeatureId>{4});
  EXPECT_EQ(m.size(), 0u);
}

TEST(FeatureMemory, LtmDetectionRehearsesToS1) {
  FeatureMemory m;
  m.SeedLongTerm(std::vector<FeatureId>{4});
  m.Update({});
  m.Update({});
  ASSERT_EQ(m.Find(4), Ltm(3));
  EXPECT_EQ(m.Update(std::vector<FeatureId>{4}).rehearsed, 1u);
  EXPECT_EQ(m.Find(4), Ltm(1));
}

TEST(FeatureMemory, OtherStageCounts) {
  FeatureMemory m(MemoryOptions{.stm_stages = 1, .ltm_stages = 2});
  m.Update(std::vector<FeatureId>{1});
  EXPECT_EQ(m.Update(std::vector<FeatureId>{1}).promoted, 1u);  // n = 1: one more detection
  EXPECT_EQ(m.Find(1), Ltm(1));
  m.Update({});
  EXPECT_EQ(m.Find(1), Ltm(2));
  EXPECT_EQ(m.Update({}).forgotten_ltm, 1u);

  FeatureMemory slow(MemoryOptions{.stm_stages = 5, .ltm_stages = 1});
  for (int day = 0; day < 5; ++day) slow.Update(std::vector<FeatureId>{2});
  EXPECT_EQ(slow.Find(2), Stm(5));
  slow.Update(std::vector<FeatureId>{2});
  EXPECT_EQ(slow.Find(2), Ltm(1));
  EXPECT_EQ(slow.Update({}).forgotten_ltm, 1u);  // r = 1: one miss forgets
}

TEST(FeatureMemory, EveryFeatureIsCountedOnceAndNeverInBothStores) {
  FeatureMemory m;
  m.SeedLongTerm(std::vector<FeatureId>{10, 11, 12});
  m.Update(std::vector<FeatureId>{10, 20, 21});
  const UpdateReport r = m.Update(std::vector<FeatureId>{11, 20, 30});
  // Before: LTM 10(S1) 11(S2) 12(S2), STM 20(S1) 21(S1); view 11 20 30.
  EXPECT_EQ(r.rehearsed, 1u);  // 11
  EXPECT_EQ(r.decayed, 2u);    // 10, 12
  EXPECT_EQ(r.advanced, 1u);   // 20
  EXPECT_EQ(r.forgotten_stm, 1u);  // 21
  EXPECT_EQ(r.added, 1u);      // 30
  EXPECT_EQ(r.detected(), 2u);
  EXPECT_EQ(m.Ids(Store::kLongTerm), (std::vector<FeatureId>{10, 11, 12}));
  EXPECT_EQ(m.Ids(Store::kShortTerm), (std::vector<FeatureId>{20, 30}));
  EXPECT_EQ(m.size(), 5u);  // one entry per id: a feature is in one store only
}

TEST(FeatureMemory, RecallReturnsTheViewFeaturesNotInLtm) {
  FeatureMemory m;
  m.SeedLongTerm(std::vector<FeatureId>{1, 2});
  m.Update(std::vector<FeatureId>{3});
  const std::vector<FeatureId> view = {7, 2, 3, 1};
  EXPECT_EQ(m.Recall(view), (std::vector<FeatureId>{7, 3}));
}

TEST(FeatureMemory, RepeatedOrKnownIdsAreErrors) {
  FeatureMemory m;
  EXPECT_THROW(m.Update(std::vector<FeatureId>{1, 1}), DataError);
  EXPECT_EQ(m.updates(), 0u);  // nothing changed
  m.SeedLongTerm(std::vector<FeatureId>{1});
  EXPECT_THROW(m.SeedLongTerm(std::vector<FeatureId>{1}), DataError);
  EXPECT_THROW(m.SeedLongTerm(std::vector<FeatureId>{2, 2}), DataError);
  EXPECT_EQ(m.size(), 1u);
}

TEST(FeatureMemory, InvalidOptionsAreConfigErrors) {
  EXPECT_THROW(FeatureMemory(MemoryOptions{.stm_stages = 0}), ConfigError);
  EXPECT_THROW(FeatureMemory(MemoryOptions{.ltm_stages = kMaxStages + 1}), ConfigError);
  const auto ini = config::IniFile::FromString("[memory]\nstm_stages = 4\nltm_stages = 9\n", "t.ini");
  const MemoryOptions o = MemoryOptions::FromConfig(ini.Section("memory"));
  EXPECT_EQ(o.stm_stages, 4);
  EXPECT_EQ(o.ltm_stages, 9);
  const auto bad = config::IniFile::FromString("[memory]\nstm_stages = 3x\n", "bad.ini");
  EXPECT_THROW(MemoryOptions::FromConfig(bad.Section("memory")), ConfigError);
}

}  // namespace
}  // namespace evermap::memory
