// The seeded mutator (seeded_mutation.h): the same mutants on every run,
// different mutants for different steps, seeds and names, never longer than
// max_len, and every kind of edit reachable from an empty input too.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <vector>

#include "seeded_mutation.h"

namespace evermap::fuzz {
namespace {

std::vector<std::vector<uint8_t>> Corpus() {
  std::vector<uint8_t> text(200);
  for (size_t i = 0; i < text.size(); ++i) text[i] = static_cast<uint8_t>('a' + i % 26);
  return {text, {0x89, 'E', 'V', 'M', 1, 2, 3, 4}, {}};
}

TEST(SeededMutation, SameInputsOnEveryRun) {
  const auto corpus = Corpus();
  const Mutator a(NameSeed("node"), corpus, 1 << 16);
  const Mutator b(NameSeed("node"), corpus, 1 << 16);
  for (size_t s = 0; s < corpus.size(); ++s) {
    for (uint64_t step = 0; step < 200; ++step) ASSERT_EQ(a.Mutate(s, step), b.Mutate(s, step));
  }
}

TEST(SeededMutation, StepsSeedsAndNamesGiveDifferentMutants) {
  const auto corpus = Corpus();
  const Mutator a(NameSeed("node"), corpus, 1 << 16);
  const Mutator b(NameSeed("graph"), corpus, 1 << 16);
  std::set<std::vector<uint8_t>> distinct;
  int same_as_other_name = 0;
  for (uint64_t step = 0; step < 500; ++step) {
    const std::vector<uint8_t> m = a.Mutate(0, step);
    distinct.insert(m);
    if (m == b.Mutate(0, step)) ++same_as_other_name;
  }
  EXPECT_GT(distinct.size(), 450u);
  EXPECT_LT(same_as_other_name, 10);
  EXPECT_NE(a.Mutate(0, 1), a.Mutate(1, 1));
  EXPECT_NE(NameSeed("node"), NameSeed("nodf"));
}

TEST(SeededMutation, MutantsChangeTheSeedAndRespectMaxLen) {
  const auto corpus = Corpus();
  const Mutator m(NameSeed("view"), corpus, 210);
  int unchanged = 0;
  size_t shorter = 0, longer = 0;
  for (uint64_t step = 0; step < 1000; ++step) {
    const std::vector<uint8_t> out = m.Mutate(0, step);
    ASSERT_LE(out.size(), 210u);
    if (out == corpus[0]) ++unchanged;
    shorter += out.size() < corpus[0].size();
    longer += out.size() > corpus[0].size();
  }
  // An edit can undo another, or rewrite a byte to its own value: rarely.
  EXPECT_LT(unchanged, 50);
  EXPECT_GT(shorter, 100u);  // truncations and deletions happen
  EXPECT_GT(longer, 100u);   // insertions and duplications too
}

TEST(SeededMutation, AnEmptySeedGrows) {
  const auto corpus = Corpus();
  const Mutator m(NameSeed("ini"), corpus, 1 << 16);
  int empty = 0;
  for (uint64_t step = 0; step < 100; ++step) empty += m.Mutate(2, step).empty();
  EXPECT_LT(empty, 30);
}

}  // namespace
}  // namespace evermap::fuzz
