#include "evermap/spectral/order_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>
#include "signal_constants.h"

namespace evermap::spectral {
namespace {

using namespace evermap::spectral::testing;

// Two true components: daily and 8-hourly.
double TwoComponents(double t) {
  const double dt = t - kT0;
  return 0.5 + 0.25 * std::cos(2 * kPi * dt / kDay - 0.4) +
         0.22 * std::cos(2 * kPi * dt / (kDay / 3) + 1.0);
}

std::vector<TimedSample> Irregular(double from, double to, uint64_t seed, bool binary) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> gap(60, 1200);
  std::vector<TimedSample> s;
  for (double t = from; t < to; t += gap(rng)) {
    const double p = TwoComponents(t);
    s.push_back({t, binary ? (p >= 0.5 ? 1.0 : 0.0) : p});
  }
  return s;
}

TEST(OrderSelection, TwoTrueComponentsChooseOrderTwo) {
  const auto all = Irregular(kT0, kT0 + 4 * kWeek, 21, false);
  const SampleSplit split = SplitAtTime(all, kT0 + 3 * kWeek);
  NonUniformOptions o;
  const OrderSelection sel = SelectNonUniformOrder(split.train, split.heldout, o, 6);
  ASSERT_EQ(sel.table.size(), 7u);
  for (const OrderError& e : sel.table) {
    SCOPED_TRACE(e.order);
    EXPECT_GE(e.heldout_error, 0.0);
    EXPECT_EQ(e.outliers, static_cast<uint64_t>(std::llround(e.train_error *
                                                             static_cast<double>(split.train.size()))));
  }
  double best = 1.0;
  for (const OrderError& e : sel.table) best = std::min(best, e.heldout_error);
  EXPECT_GT(sel.table[1].heldout_error, best);
  EXPECT_GT(sel.table[0].heldout_mse, sel.table[1].heldout_mse);
  EXPECT_GT(sel.table[1].heldout_mse, 10 * sel.table[2].heldout_mse);
  EXPECT_EQ(sel.table[2].heldout_error, best);
  EXPECT_EQ(sel.chosen_order, 2);
  EXPECT_LT(sel.table[2].heldout_mse, 1e-4);
}

TEST(OrderSelection, BinaryDailyPlusWeeklyHeldOutMinimalAtOrderTwoOrMore) {
  // s = [cos(daily) + cos(weekly) >= 0]: order 1 cannot follow both.
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> gap(60, 1800);
  std::vector<TimedSample> all;
  for (double t = kT0; t < kT0 + 5 * kWeek; t += gap(rng)) {
    const double dt = t - kT0;
    const double x = std::cos(2 * kPi * dt / kDay) + std::cos(2 * kPi * dt / kWeek - 1.0);
    all.push_back({t, x >= 0 ? 1.0 : 0.0});
  }
  const SampleSplit split = SplitAtTime(all, kT0 + 4 * kWeek);
  const OrderSelection sel = SelectNonUniformOrder(split.train, split.heldout, {}, 5);
  double best = 1.0;
  for (const OrderError& e : sel.table) best = std::min(best, e.heldout_error);
  EXPECT_GE(sel.chosen_order, 2);
  EXPECT_GT(sel.table[1].heldout_error, best + 0.05);
  EXPECT_EQ(sel.table[static_cast<size_t>(sel.chosen_order)].heldout_error, best);
  for (int o = 0; o < sel.chosen_order; ++o) {
    EXPECT_GT(sel.table[static_cast<size_t>(o)].heldout_error, best);
  }
}

TEST(OrderSelection, GenericFitCallbackAndTieBreaking) {
  // A fake model family: the error is 0.3, 0.1, 0.1, 0.12 for orders 0..3.
  std::vector<TimedSample> train, heldout;
  for (int i = 0; i < 100; ++i) heldout.push_back({static_cast<double>(i), 1.0});
  train = heldout;
  const auto fit = [](int order) -> Predictor {
    const int wrong = order == 0 ? 30 : order == 3 ? 12 : 10;
    return [wrong](double t) { return t < wrong ? 0.0 : 1.0; };
  };
  OrderSelection sel = SelectOrder(train, heldout, 3, fit);
  EXPECT_EQ(sel.chosen_order, 1);  // smallest order with the minimal error
  EXPECT_DOUBLE_EQ(sel.table[0].heldout_error, 0.3);
  EXPECT_DOUBLE_EQ(sel.table[3].train_mse, 0.12);
  EXPECT_EQ(sel.table[3].outliers, 12u);
  sel = SelectOrder(train, heldout, 3, fit, 0.25);
  EXPECT_EQ(sel.chosen_order, 0);  // within the tolerance of the best
  sel = SelectOrder(train, {}, 3, fit);
  EXPECT_EQ(sel.chosen_order, 1);  // no held-out samples: training error
  EXPECT_THROW(SelectOrder(train, heldout, -1, fit), std::invalid_argument);
  EXPECT_THROW(SelectOrder(train, heldout, 1, [](int) { return Predictor{}; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace evermap::spectral
