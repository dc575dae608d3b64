#include "evermap/spectral/spectral_array.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "signal_constants.h"

namespace evermap::spectral {
namespace {

using namespace evermap::spectral::testing;

// States of several kinds observed every 10 minutes for 3 weeks, each state
// seen in a random ~70% of the epochs (the others are gaps):
//   kind 0 always 0, kind 1 always 1, kind 2 daily square, kind 3 weekly
//   square, kind 4 constant until day 9 then daily, kind 5 probability.
double Truth(size_t state, double t) {
  const double dt = t - kT0;
  const double h = std::fmod(dt, kDay) / 3600.0;
  const double phase = static_cast<double>(state % 7);
  switch (state % 6) {
    case 0: return 0.0;
    case 1: return 1.0;
    case 2: return (h >= 8 + phase && h < 16 + phase) ? 1.0 : 0.0;
    case 3: return std::fmod(dt, kWeek) < (1 + phase * 0.5) * kDay ? 1.0 : 0.0;
    case 4: return dt < 9 * kDay ? 1.0 : (h >= 12 ? 1.0 : 0.0);
    default: return 0.5 + 0.4 * std::cos(2 * kPi * dt / kDay - phase);
  }
}

struct Fixture {
  size_t n;
  NonUniformOptions options;
  SpectralArrayBuilder builder;
  std::vector<NonUniformModel> models;
  Fixture(size_t n_states, int order, uint64_t seed)
      : n(n_states), options(MakeOptions(order)), builder(n_states, options, kT0) {
    for (size_t s = 0; s < n; ++s) models.emplace_back(options, kT0);
    std::mt19937_64 rng(seed);
    std::bernoulli_distribution seen(0.7);
    std::vector<StateValue> batch;
    for (double t = kT0; t < kT0 + 3 * kWeek; t += 600) {
      batch.clear();
      for (uint32_t s = 0; s < n; ++s) {
        if (!seen(rng)) continue;
        batch.push_back({s, Truth(s, t)});
        models[s].Add(t, Truth(s, t));
      }
      builder.Add(t, batch);
    }
  }
  static NonUniformOptions MakeOptions(int order) {
    NonUniformOptions o;
    o.order = order;
    o.extra_periods_s = {kDay * 1.5};
    return o;
  }
};

TEST(SpectralArray, PredictAllMatchesPerStateModels) {
  Fixture f(60, 3, 11);
  const SpectralArray a = f.builder.Finish();
  ASSERT_EQ(a.size(), f.n);
  for (double t = kT0 + 3 * kWeek; t < kT0 + 4 * kWeek; t += 7777) {
    const std::vector<float> p = a.PredictAll(t);
    for (size_t s = 0; s < f.n; ++s) {
      EXPECT_NEAR(p[s], f.models[s].Estimate(t), 2e-5) << "state " << s;
      EXPECT_NEAR(a.Estimate(s, t), f.models[s].Estimate(t), 2e-5) << "state " << s;
    }
  }
  // Components as the model chose them.
  for (size_t s = 0; s < f.n; ++s) {
    const auto mine = a.ComponentsOf(s);
    const auto ref = f.models[s].indexed_components();
    ASSERT_EQ(mine.size(), ref.size()) << s;
    for (size_t i = 0; i < ref.size(); ++i) EXPECT_EQ(mine[i].candidate, ref[i].candidate);
    EXPECT_NEAR(a.Gain(s), f.models[s].gain(), 1e-5);
  }
  // Static kinds (0, 1) cost nothing beyond the gain.
  EXPECT_TRUE(a.ComponentsOf(0).empty());
  EXPECT_TRUE(a.ComponentsOf(1).empty());
  EXPECT_FALSE(a.ComponentsOf(2).empty());
  EXPECT_FALSE(a.ComponentsOf(4).empty());  // changed late: backfilled exactly
}

TEST(SpectralArray, TopKAndThresholdMatchBruteForce) {
  Fixture f(90, 2, 12);
  const SpectralArray a = f.builder.Finish();
  for (double t : {kT0 + 3 * kWeek + 3600.0, kT0 + 3 * kWeek + 13 * 3600.0}) {
    const std::vector<float> p = a.PredictAll(t);
    std::vector<ScoredState> brute;
    for (uint32_t s = 0; s < p.size(); ++s) brute.push_back({s, p[s]});
    std::stable_sort(brute.begin(), brute.end(),
                     [](const ScoredState& x, const ScoredState& y) { return x.estimate > y.estimate; });
    for (size_t k : {size_t{0}, size_t{1}, size_t{7}, size_t{90}, size_t{200}}) {
      const auto top = a.TopK(t, k);
      ASSERT_EQ(top.size(), std::min(k, p.size()));
      for (size_t i = 0; i < top.size(); ++i) {
        EXPECT_EQ(top[i].state, brute[i].state);
        EXPECT_EQ(top[i].estimate, brute[i].estimate);
      }
    }
    for (double thr : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      std::vector<uint32_t> expect;
      for (uint32_t s = 0; s < p.size(); ++s) {
        if (p[s] >= thr) expect.push_back(s);
      }
      EXPECT_EQ(a.AboveThreshold(t, thr), expect);
    }
  }
}

TEST(SpectralArray, MemoryBudget) {
  // All static: 2 bytes per state beyond the fixed part.
  const size_t n = 10000;
  SpectralArrayBuilder statics(n, NonUniformOptions{}, kT0);
  std::vector<StateValue> batch;
  for (uint32_t s = 0; s < n; ++s) batch.push_back({s, (s % 3) ? 1.0 : 0.0});
  for (int i = 0; i < 500; ++i) statics.Add(kT0 + 600.0 * i, batch);
  for (int order : {0, 4}) {
    const SpectralArray a = statics.Finish(order);
    EXPECT_EQ(a.dynamic_count(), 0u);
    EXPECT_EQ(a.MemoryBytes() - a.FixedBytes(), 2 * n);
  }
  EXPECT_EQ(statics.dynamic_count(), 0u);
  // Order-n states: at most 8n + 16 bytes each.
  for (int order : {1, 2, 4, 8}) {
    Fixture f(120, order, 13);
    const SpectralArray a = f.builder.Finish();
    const size_t per_state = a.MemoryBytes() - a.FixedBytes();
    size_t budget = 0;
    for (size_t s = 0; s < f.n; ++s) {
      const size_t k = a.ComponentsOf(s).size();
      budget += k == 0 ? 2 : 8 * k + 16;
    }
    EXPECT_LE(per_state, budget);
    EXPECT_EQ(per_state, 2 * f.n + 8 * a.dynamic_count() + 8 * a.component_count());
    EXPECT_GT(a.dynamic_count(), 0u);
  }
  // Order 0: everything static.
  Fixture f(30, 0, 14);
  EXPECT_EQ(f.builder.Finish().MemoryBytes() - f.builder.Finish().FixedBytes(), 2 * f.n);
}

TEST(SpectralArray, UnknownStatesDoNotBias) {
  SpectralArrayBuilder b(3, NonUniformOptions{}, kT0);
  // State 0 is seen only 09:00-17:00, always 1; state 1 only at night,
  // always 0; state 2 is never seen.
  for (double t = kT0; t < kT0 + 3 * kWeek; t += 600) {
    const double h = std::fmod(t - kT0, kDay) / 3600.0;
    if (h >= 9 && h < 17) b.Add(t, 0, 1.0);
    if (h < 5) b.Add(t, 1, 0.0);
  }
  const SpectralArray a = b.Finish(4, 0.25);
  EXPECT_EQ(a.dynamic_count(), 0u);
  EXPECT_EQ(b.dynamic_count(), 0u);
  for (double t = kT0; t < kT0 + 2 * kDay; t += 1000) {
    EXPECT_DOUBLE_EQ(a.Estimate(0, t), 1.0);
    EXPECT_DOUBLE_EQ(a.Estimate(1, t), 0.0);
    EXPECT_NEAR(a.Estimate(2, t), 0.25, 1e-5);
  }
  EXPECT_EQ(b.ObservationCount(2), 0u);
}

TEST(SpectralArray, BuilderRejectsBadObservations) {
  SpectralArrayBuilder b(4, NonUniformOptions{});
  b.Add(kT0 + 100, 1, 0.5);
  EXPECT_THROW(b.Add(kT0 + 200, 4, 0.5), DataError);
  EXPECT_THROW(b.Add(kT0 + 200, 0, 1.5), DataError);
  EXPECT_THROW(b.Add(kT0 + 50, 0, 0.5), DataError);  // time goes back
  EXPECT_THROW(b.Add(NAN, 0, 0.5), DataError);
  b.Add(kT0 + 100, 2, 1.0);  // same time again is fine
  EXPECT_EQ(b.ObservationCount(1), 1u);
  EXPECT_EQ(b.Finish().t0_s(), kT0 + 100);
}

TEST(SpectralArray, SerializeRoundTripAndRejectsCorruption) {
  Fixture f(24, 2, 15);
  const SpectralArray a = f.builder.Finish();
  ByteWriter w;
  a.Serialize(w);
  ByteReader r(w.bytes(), "array");
  const SpectralArray b = SpectralArray::Deserialize(r);
  r.ExpectEnd();
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(b.MemoryBytes(), a.MemoryBytes());
  const double t = kT0 + 22 * kDay;
  EXPECT_EQ(a.PredictAll(t), b.PredictAll(t));
  const std::vector<uint8_t> bytes(w.bytes().begin(), w.bytes().end());
  for (size_t len = 0; len < bytes.size(); ++len) {
    ByteReader rr(std::span<const uint8_t>(bytes).first(len), "truncated");
    EXPECT_THROW(SpectralArray::Deserialize(rr), DataError) << len;
  }
  // A candidate index out of range in the last component.
  std::vector<uint8_t> bad = bytes;
  bad[bad.size() - 1] = 0xFF;
  bad[bad.size() - 2] = 0xFF;
  ByteReader rb(bad, "bad");
  EXPECT_THROW(SpectralArray::Deserialize(rb), DataError);
}

// The gain and components of every state of two arrays, compared exactly.
void ExpectSameStates(const SpectralArray& a, const SpectralArray& b, const std::vector<uint32_t>& b_of_a) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a.Gain(s), b.Gain(b_of_a[s])) << "state " << s;
    const auto ca = a.ComponentsOf(s), cb = b.ComponentsOf(b_of_a[s]);
    ASSERT_EQ(ca.size(), cb.size()) << "state " << s;
    for (size_t i = 0; i < ca.size(); ++i) {
      ASSERT_EQ(ca[i].candidate, cb[i].candidate);
      ASSERT_EQ(ca[i].re, cb[i].re);
      ASSERT_EQ(ca[i].im, cb[i].im);
    }
  }
}

TEST(SpectralArray, StatesAddedWhileObservingFitAsIfKnownFromTheStart) {
  // States discovered one by one (the streaming octree builder): state s is
  // added just before its first observation.
  const NonUniformOptions o = Fixture::MakeOptions(3);
  const size_t n = 24;
  SpectralArrayBuilder upfront(n, o, kT0), grown(0, o, kT0);
  std::mt19937_64 rng(5);
  std::bernoulli_distribution seen(0.7);
  std::vector<StateValue> batch;
  for (double t = kT0; t < kT0 + 2 * kWeek; t += 1800) {
    batch.clear();
    const size_t known = std::min(n, static_cast<size_t>((t - kT0) / kDay) * 2 + 1);
    for (uint32_t s = 0; s < known; ++s) {
      if (seen(rng)) batch.push_back({s, Truth(s, t)});
    }
    if (grown.size() < known) grown.AddStates(known - grown.size());
    upfront.Add(t, batch);
    grown.Add(t, batch);
  }
  grown.AddStates(n - grown.size());
  std::vector<uint32_t> same(n);
  for (uint32_t s = 0; s < n; ++s) same[s] = s;
  ExpectSameStates(upfront.Finish(), grown.Finish(), same);
  EXPECT_GT(grown.Finish().dynamic_count(), 0u);
}

TEST(SpectralArray, RenumberedMovesEveryStateWithItsModel) {
  Fixture f(12, 3, 9);
  const SpectralArray a = f.builder.Finish();
  ASSERT_GT(a.dynamic_count(), 2u);
  std::vector<uint32_t> to(a.size());
  for (uint32_t s = 0; s < to.size(); ++s) to[s] = static_cast<uint32_t>((s * 5 + 3) % to.size());
  const SpectralArray b = a.Renumbered(to);
  ExpectSameStates(a, b, to);
  EXPECT_EQ(b.dynamic_count(), a.dynamic_count());
  EXPECT_EQ(b.component_count(), a.component_count());
  const double t = kT0 + 3 * kWeek + 7 * 3600;
  for (uint32_t s = 0; s < a.size(); ++s) EXPECT_EQ(a.EstimateRaw(s, t), b.EstimateRaw(to[s], t));
  // It serialises like any array (dynamic states ascending).
  ByteWriter w;
  b.Serialize(w);
  ByteReader r(w.bytes(), "renumbered");
  EXPECT_NO_THROW(SpectralArray::Deserialize(r));

  std::vector<uint32_t> twice = to;
  twice[1] = twice[0];
  EXPECT_THROW(a.Renumbered(twice), DataError);
  EXPECT_THROW(a.Renumbered(std::vector<uint32_t>(a.size() - 1, 0)), DataError);
}

}  // namespace
}  // namespace evermap::spectral
