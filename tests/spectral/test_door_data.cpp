// The real office-door data (tests/data/door-1hz): train on the week,
// predict days 8 and 9, compare with the reference figures in the README.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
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

// Error (%) on day 8 and day 9 of the model trained on the week, per order.
struct DayErrors {
  double day8, day9;
};

// The public FreMEn reference algorithm (tests/data/door-1hz/README.md),
// FFT bins 1..99, orders 0..3: the known truth, within 1 percentage point.
constexpr DayErrors kReference[] = {{35.8, 26.7}, {11.6, 10.6}, {3.2, 4.7}, {11.1, 9.5}};

// This implementation, measured for orders 0..5 (identical for bins 1..99
// and the whole range on this data) and stored here: a regression moves an
// error by more than 0.05 points (43 of 86400 samples) or an outlier count
// by more than 5. Order 3 onwards overfits the week: day 9 gets worse.
constexpr DayErrors kMeasured[] = {{35.812, 26.653}, {11.588, 10.627}, {3.234, 4.693},
                                   {11.097, 9.450},  {8.344, 17.699},  {7.163, 18.646}};
constexpr size_t kMeasuredOutliers[] = {350, 364, 362, 358, 358, 360};
constexpr double kMeasuredTolerance = 0.05;

TEST(DoorData, ReproducesTheReferenceErrorTable) {
  const auto day8 = ReadStates("day8.txt"), day9 = ReadStates("day9.txt");
  UniformOptions ref;
  ref.first_bin = 1;
  ref.last_bin = 99;
  UniformModel reference = UniformModel::Fit(0.0, 1.0, Week(), ref);
  UniformModel full = UniformModel::Fit(0.0, 1.0, Week(), UniformOptions{});
  std::printf("order | bins 1..99: day8 day9 | whole range: day8 day9 | outliers (1..99 / whole)\n");
  for (int64_t order = 0; order <= 5; ++order) {
    SCOPED_TRACE("order " + std::to_string(order));
    reference.Update(order);
    full.Update(order);
    const double e8 = ErrorPercent(reference, day8, 604800.0), e9 = ErrorPercent(reference, day9, 691200.0);
    const double f8 = ErrorPercent(full, day8, 604800.0), f9 = ErrorPercent(full, day9, 691200.0);
    std::printf("%5lld | %7.3f %% %7.3f %% | %7.3f %% %7.3f %% | %zu / %zu\n", static_cast<long long>(order),
                e8, e9, f8, f9, reference.outliers().size(), full.outliers().size());
    const size_t k = static_cast<size_t>(order);
    if (k < std::size(kReference)) {
      EXPECT_NEAR(e8, kReference[k].day8, 1.0);
      EXPECT_NEAR(e9, kReference[k].day9, 1.0);
    }
    EXPECT_NEAR(e8, kMeasured[k].day8, kMeasuredTolerance);
    EXPECT_NEAR(e9, kMeasured[k].day9, kMeasuredTolerance);
    EXPECT_NEAR(f8, kMeasured[k].day8, kMeasuredTolerance);
    EXPECT_NEAR(f9, kMeasured[k].day9, kMeasuredTolerance);
    EXPECT_NEAR(static_cast<double>(reference.outliers().size()), static_cast<double>(kMeasuredOutliers[k]), 5.0);
    EXPECT_NEAR(static_cast<double>(full.outliers().size()), static_cast<double>(kMeasuredOutliers[k]), 5.0);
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
  // Measured: 11.641 % (order 2, against 4.693 % from the week alone);
  // stored with the same tolerance as the table.
  const double e9 = ErrorPercent(m, day9, 691200.0);
  std::printf("trained on week + day 8 (order %lld): day 9 error %.3f %%\n", static_cast<long long>(m.order()), e9);
  EXPECT_EQ(m.order(), 2);
  EXPECT_NEAR(e9, 11.641, kMeasuredTolerance);
}

}  // namespace
}  // namespace evermap::spectral
