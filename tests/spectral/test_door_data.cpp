// The real office-door data (tests/data/door-1hz): train on the week,
// predict days 8 and 9, compare with the reference figures in the README.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/spectral/uniform_model.h"
#include "test_files.h"

namespace evermap::spectral {
namespace {

std::vector<SampleState> ReadStates(const std::string& name) {
  const auto path = evermap::testing::SourceDir() / "tests/data/door-1hz" / name;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<SampleState> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    out.push_back(line[0] == '1' ? SampleState::kOne : SampleState::kZero);
  }
  return out;
}

const std::vector<SampleState>& Week() {
  static const auto v = ReadStates("week.txt");
  return v;
}

// mean((Estimate(t) >= 0.5) != s(t)) over a day starting at t_first.
double ErrorPercent(const UniformModel& m, const std::vector<SampleState>& day, double t_first) {
  int64_t wrong = 0;
  for (size_t i = 0; i < day.size(); ++i) {
    wrong += m.State(t_first + static_cast<double>(i)) != (day[i] == SampleState::kOne);
  }
  return 100.0 * static_cast<double>(wrong) / static_cast<double>(day.size());
}

TEST(DoorData, FilesHaveTheDocumentedSizes) {
  EXPECT_EQ(Week().size(), 604800u);
  EXPECT_EQ(ReadStates("day8.txt").size(), 86400u);
  EXPECT_EQ(ReadStates("day9.txt").size(), 86400u);
}

TEST(DoorData, ReproducesTheReferenceErrorTableWithBins1To99) {
  const auto day8 = ReadStates("day8.txt"), day9 = ReadStates("day9.txt");
  const double expected8[] = {35.8, 11.6, 3.2}, expected9[] = {26.7, 10.6, 4.7};
  UniformOptions ref;
  ref.first_bin = 1;
  ref.last_bin = 99;
  UniformModel reference = UniformModel::Fit(0.0, 1.0, Week(), ref);
  UniformModel full = UniformModel::Fit(0.0, 1.0, Week(), UniformOptions{});
  std::printf("order | bins 1..99: day8 day9 | whole range: day8 day9 | outliers (1..99 / whole)\n");
  for (int64_t order = 0; order <= 5; ++order) {
    reference.Update(order);
    full.Update(order);
    const double e8 = ErrorPercent(reference, day8, 604800.0), e9 = ErrorPercent(reference, day9, 691200.0);
    const double f8 = ErrorPercent(full, day8, 604800.0), f9 = ErrorPercent(full, day9, 691200.0);
    std::printf("%5lld | %5.1f %% %5.1f %% | %5.1f %% %5.1f %% | %zu / %zu\n", static_cast<long long>(order), e8,
                e9, f8, f9, reference.outliers().size(), full.outliers().size());
    if (order <= 2) {
      EXPECT_NEAR(e8, expected8[order], 1.0) << "order " << order;
      EXPECT_NEAR(e9, expected9[order], 1.0) << "order " << order;
    }
  }
}

TEST(DoorData, WeekIsStoredLosslesslyInAFewKilobytes) {
  const UniformModel m = UniformModel::Fit(0.0, 1.0, Week(), UniformOptions{});
  ByteWriter w;
  m.Serialize(w);
  std::printf("week, order %lld: %zu outlier boundaries, %zu bytes serialized\n",
              static_cast<long long>(m.order()), m.outliers().size(), w.size());
  EXPECT_GT(m.outliers().size(), 200u);
  EXPECT_LT(m.outliers().size(), 500u);
  EXPECT_LT(w.size(), 2500u);
  ByteReader r(w.bytes(), "week model");
  const UniformModel loaded = UniformModel::Deserialize(r);
  r.ExpectEnd();
  for (size_t i = 0; i < Week().size(); ++i) {
    ASSERT_EQ(loaded.RetrieveSample(static_cast<int64_t>(i)), Week()[i]) << i;
    ASSERT_EQ(m.RetrieveSample(static_cast<int64_t>(i)), Week()[i]) << i;
  }
}

TEST(DoorData, AddingDay8ThenUpdatingKeepsEverySample) {
  const auto day8 = ReadStates("day8.txt"), day9 = ReadStates("day9.txt");
  UniformModel m = UniformModel::Fit(0.0, 1.0, Week(), UniformOptions{});
  for (SampleState s : day8) m.Add(s);
  ByteWriter w;
  m.Serialize(w);
  ByteReader r(w.bytes(), "week+day8");
  UniformModel loaded = UniformModel::Deserialize(r);
  m.Update();
  loaded.Update(3);
  std::vector<SampleState> all = Week();
  all.insert(all.end(), day8.begin(), day8.end());
  for (size_t i = 0; i < all.size(); ++i) {
    ASSERT_EQ(loaded.RetrieveSample(static_cast<int64_t>(i)), all[i]) << i;
    ASSERT_EQ(m.RetrieveSample(static_cast<int64_t>(i)), all[i]) << i;
  }
  std::printf("trained on week + day 8 (order 2): day 9 error %.1f %%\n", ErrorPercent(m, day9, 691200.0));
}

}  // namespace
}  // namespace evermap::spectral
