#include "evermap/spectral/uniform_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"

namespace evermap::spectral {
namespace {

using S = SampleState;
constexpr double kPi = std::numbers::pi;

std::vector<S> RandomStates(size_t n, double p_unknown, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<S> out(n);
  for (auto& s : out) {
    const double x = u(rng);
    s = x < p_unknown ? S::kUnknown : (x < p_unknown + (1 - p_unknown) / 2 ? S::kZero : S::kOne);
  }
  return out;
}

// A binary signal from thresholded sinusoids (periods in samples).
std::vector<S> Thresholded(size_t n, std::vector<double> periods, std::vector<double> weights) {
  std::vector<S> out(n);
  for (size_t i = 0; i < n; ++i) {
    double v = 0;
    for (size_t k = 0; k < periods.size(); ++k) v += weights[k] * std::cos(2 * kPi * static_cast<double>(i) / periods[k] + 0.3 * static_cast<double>(k));
    out[i] = v > 0 ? S::kOne : S::kZero;
  }
  return out;
}

UniformModel RoundTrip(const UniformModel& m) {
  ByteWriter w;
  m.Serialize(w);
  ByteReader r(w.bytes(), "round trip");
  UniformModel back = UniformModel::Deserialize(r);
  r.ExpectEnd();
  return back;
}

void ExpectLossless(const UniformModel& m, const std::vector<S>& samples) {
  ASSERT_EQ(m.sample_count(), static_cast<int64_t>(samples.size()));
  for (size_t i = 0; i < samples.size(); ++i) {
    ASSERT_EQ(m.RetrieveSample(static_cast<int64_t>(i)), samples[i]) << "sample " << i;
  }
  EXPECT_EQ(m.RetrieveSample(-1), S::kUnknown);
  EXPECT_EQ(m.RetrieveSample(static_cast<int64_t>(samples.size())), S::kUnknown);
  EXPECT_EQ(m.ReconstructSamples(0, static_cast<int64_t>(samples.size())), samples);
}

void ExpectLosslessAlsoAfterLoad(const UniformModel& m, const std::vector<S>& samples) {
  ExpectLossless(m, samples);
  const UniformModel back = RoundTrip(m);
  ExpectLossless(back, samples);
  EXPECT_EQ(back.outliers(), m.outliers());
  EXPECT_EQ(back.gaps(), m.gaps());
  EXPECT_EQ(back.gain(), m.gain());
}

std::vector<double> Periods(const UniformModel& m) {
  std::vector<double> out;
  for (const Component& c : m.components()) out.push_back(c.period_s);
  return out;
}

TEST(UniformModel, SquareWaveRecoversItsPeriod) {
  std::vector<S> s(86400);
  for (size_t i = 0; i < s.size(); ++i) s[i] = (i % 3600) < 1800 ? S::kOne : S::kZero;
  UniformOptions o;
  o.order = 3;
  const UniformModel m = UniformModel::Fit(100.0, 1.0, s, o);
  ASSERT_EQ(m.components().size(), 3u);
  EXPECT_DOUBLE_EQ(m.components()[0].period_s, 3600.0);  // fundamental, then odd harmonics
  EXPECT_DOUBLE_EQ(m.components()[1].period_s, 1200.0);
  EXPECT_DOUBLE_EQ(m.components()[2].period_s, 720.0);
  EXPECT_NEAR(m.components()[0].amplitude, 2.0 / kPi, 1e-3);
  EXPECT_DOUBLE_EQ(m.gain(), 0.5);
  // In phase with the wave: p is high in the first half of each hour.
  EXPECT_GT(m.Estimate(100.0 + 900.0), 0.9);
  EXPECT_LT(m.Estimate(100.0 + 2700.0), 0.1);
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, SumOfSinusoidsRecoversBothPeriodsInSeconds) {
  const auto s = Thresholded(100000, {5000.0, 800.0}, {1.0, 0.7});
  UniformOptions o;
  o.order = 4;
  const UniformModel m = UniformModel::Fit(0.0, 2.0, s, o);  // Δt = 2 s
  const auto p = Periods(m);
  EXPECT_EQ(p[0], 10000.0);
  EXPECT_NE(std::find(p.begin(), p.end(), 1600.0), p.end());
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, CandidateRangeRestrictsPeriodsAndBins) {
  const auto s = Thresholded(20000, {2000.0, 100.0}, {0.4, 1.0});
  UniformOptions o;
  o.order = 1;
  EXPECT_EQ(Periods(UniformModel::Fit(0, 1, s, o))[0], 100.0);
  o.min_period_s = 500.0;
  EXPECT_EQ(Periods(UniformModel::Fit(0, 1, s, o))[0], 2000.0);
  o = UniformOptions{};
  o.order = 1;
  o.first_bin = 1;
  o.last_bin = 99;  // period 100 is bin 200
  EXPECT_EQ(Periods(UniformModel::Fit(0, 1, s, o))[0], 2000.0);
  o.last_bin = 9;  // the signal repeats every 2000 samples: only bins 10, 20, ... are non-zero
  EXPECT_TRUE(UniformModel::Fit(0, 1, s, o).components().empty());
  o.last_bin = 10;
  o.max_period_s = 5000.0;  // bins >= 4
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  ASSERT_EQ(m.components().size(), 1u);
  EXPECT_EQ(m.components()[0].period_s, 2000.0);
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, EqualMagnitudesPreferTheLowerBin) {
  // [1,0,0,0]: every S_k = 1.
  const std::vector<S> s = {S::kOne, S::kZero, S::kZero, S::kZero};
  UniformOptions o;
  o.order = 1;
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  ASSERT_EQ(m.components().size(), 1u);
  EXPECT_EQ(m.components()[0].period_s, 4.0);
  EXPECT_DOUBLE_EQ(m.components()[0].amplitude, 0.5);
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, NyquistComponentAndPhaseConvention) {
  const std::vector<S> s = {S::kZero, S::kOne};
  UniformOptions o;
  o.order = 1;
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  ASSERT_EQ(m.components().size(), 1u);
  EXPECT_EQ(m.components()[0].period_s, 2.0);
  EXPECT_DOUBLE_EQ(m.components()[0].amplitude, 0.5);
  EXPECT_DOUBLE_EQ(m.components()[0].phase_rad, kPi);  // (−π, π]
  EXPECT_NEAR(m.Estimate(0.0), 0.0, 1e-12);
  EXPECT_NEAR(m.Estimate(1.0), 1.0, 1e-12);
  EXPECT_TRUE(m.outliers().empty());
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, HalfProbabilityIsStateOne) {
  std::vector<S> s(1001);
  for (size_t i = 0; i < s.size(); ++i) s[i] = i % 2 ? S::kOne : S::kZero;
  s.back() = S::kUnknown;  // 500 zeros, 500 ones known
  UniformOptions o;
  o.order = 0;
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  EXPECT_EQ(m.gain(), 0.5);
  EXPECT_EQ(m.Estimate(3.0), 0.5);
  EXPECT_TRUE(m.State(3.0));
  EXPECT_TRUE(m.ModelStateAt(0));
  EXPECT_EQ(m.outliers().size(), 1000u);  // every zero is an outlier interval of its own
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, EmptyConstantAndUnknownSignals) {
  const UniformModel empty(5.0, 0.5);
  EXPECT_EQ(empty.sample_count(), 0);
  EXPECT_EQ(empty.gain(), 0.5);
  EXPECT_EQ(empty.Retrieve(5.0), S::kUnknown);
  EXPECT_TRUE(empty.State(5.0));
  ExpectLosslessAlsoAfterLoad(UniformModel::Fit(0, 1, {}, {}), {});
  for (S value : {S::kZero, S::kOne, S::kUnknown}) {
    for (size_t n : {1u, 2u, 3u, 1000u, 4097u}) {
      const std::vector<S> s(n, value);
      const UniformModel m = UniformModel::Fit(0, 1, s, {});
      EXPECT_TRUE(m.components().empty());
      EXPECT_EQ(m.gain(), value == S::kOne ? 1.0 : value == S::kZero ? 0.0 : 0.5);
      // All-unknown: gain 0.5 gives s' = 1 against the held initial 0: one boundary.
      EXPECT_EQ(m.outliers().size(), value == S::kUnknown ? 1u : 0u);
      ExpectLosslessAlsoAfterLoad(m, s);
    }
  }
}

TEST(UniformModel, GapsAreNeverZeros) {
  std::vector<S> s(1000, S::kOne);
  for (size_t i = 100; i < 400; ++i) s[i] = S::kUnknown;
  const UniformModel m = UniformModel::Fit(0, 1, s, {});
  EXPECT_EQ(m.gain(), 1.0);
  EXPECT_EQ(m.known_count(), 700);
  EXPECT_EQ(m.Retrieve(150.0), S::kUnknown);
  EXPECT_EQ(m.Estimate(150.0), 1.0);
  EXPECT_EQ(m.gaps().size(), 2u);
  ExpectLosslessAlsoAfterLoad(m, s);
}

TEST(UniformModel, RandomSignalsAreLosslessAtAwkwardLengths) {
  uint32_t seed = 10;
  for (size_t n : {1u, 2u, 3u, 5u, 17u, 1023u, 1024u, 1025u, 65537u, 100003u}) {
    for (int64_t order : {0, 1, 3, 8}) {
      const auto s = RandomStates(n, n % 2 ? 0.1 : 0.0, seed++);
      UniformOptions o;
      o.order = order;
      const UniformModel m = UniformModel::Fit(3.5, 0.25, s, o);
      EXPECT_LE(m.components().size(), static_cast<size_t>(order));
      ExpectLosslessAlsoAfterLoad(m, s);
    }
  }
}

TEST(UniformModel, AddUpdateAndOrderChangesKeepRetrieveBitExact) {
  // A periodic signal with noise and gaps: model crossings inside blocks
  // exercise the incremental s'(i) of Add() against the batch one on load.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](size_t i) {
    if (u(rng) < 0.02) return S::kUnknown;
    const bool periodic = std::sin(2 * kPi * static_cast<double>(i) / 1500.0) > 0.2;
    return (periodic != (u(rng) < 0.05)) ? S::kOne : S::kZero;
  };
  std::vector<S> truth;
  for (size_t i = 0; i < 5000; ++i) truth.push_back(sample(i));
  UniformOptions o;
  o.order = 2;
  UniformModel m = UniformModel::Fit(0, 1, truth, o);
  for (int cycle = 0; cycle < 6; ++cycle) {
    const size_t add = 1000 + 777 * static_cast<size_t>(cycle);
    for (size_t k = 0; k < add; ++k) {
      truth.push_back(sample(truth.size()));
      m.Add(truth.back());
    }
    ExpectLosslessAlsoAfterLoad(m, truth);
    if (cycle % 3 == 1) m = RoundTrip(m);  // continue adding to a loaded model
    m.Update((cycle * 5) % 7);
    ExpectLosslessAlsoAfterLoad(m, truth);
  }
  // Adding to an empty model works too.
  UniformModel fresh(0, 60.0);
  std::vector<S> part(truth.begin(), truth.begin() + 3000);
  for (S s : part) fresh.Add(s);
  ExpectLosslessAlsoAfterLoad(fresh, part);
  fresh.Update(4);
  ExpectLosslessAlsoAfterLoad(fresh, part);
}

TEST(UniformModel, ModelStateIsTheSameInAnyQueryOrder) {
  const auto s = Thresholded(9000, {700.0, 130.0}, {1.0, 0.8});
  UniformOptions o;
  o.order = 5;
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  std::vector<bool> forward;
  for (int64_t i = 0; i < 9000; ++i) forward.push_back(m.ModelStateAt(i));
  std::mt19937 rng(3);
  for (int k = 0; k < 3000; ++k) {
    const int64_t i = static_cast<int64_t>(rng() % 9000);
    ASSERT_EQ(m.ModelStateAt(i), forward[static_cast<size_t>(i)]) << i;
  }
  // And it is the state the outliers were computed against.
  for (int64_t i = 0; i < 9000; ++i) {
    if (s[static_cast<size_t>(i)] == S::kUnknown) continue;
    ASSERT_EQ(forward[static_cast<size_t>(i)] != m.outliers().Contains(i), s[static_cast<size_t>(i)] == S::kOne);
  }
}

TEST(UniformModel, RetrieveMapsTimesToTheNearestSample) {
  const std::vector<S> s = {S::kZero, S::kOne, S::kUnknown, S::kOne};
  const UniformModel m = UniformModel::Fit(1000.0, 10.0, s, {});
  EXPECT_EQ(m.Retrieve(1010.0), S::kOne);
  EXPECT_EQ(m.Retrieve(1004.9), S::kZero);
  EXPECT_EQ(m.Retrieve(1005.1), S::kOne);
  EXPECT_EQ(m.Retrieve(1020.0), S::kUnknown);
  EXPECT_EQ(m.Retrieve(996.0), S::kZero);
  EXPECT_EQ(m.Retrieve(994.0), S::kUnknown);  // nearer to sample −1 (t = 990)
  EXPECT_EQ(m.Retrieve(990.0), S::kUnknown);
  EXPECT_EQ(m.Retrieve(1e300), S::kUnknown);
  EXPECT_EQ(m.Retrieve(std::nan("")), S::kUnknown);
  EXPECT_EQ(m.Reconstruct(990.0, 1040.0),
            (std::vector<S>{S::kUnknown, S::kZero, S::kOne, S::kUnknown, S::kOne, S::kUnknown}));
  EXPECT_TRUE(m.Reconstruct(1030.0, 1000.0).empty());
}

TEST(UniformModel, OptionsFromConfigAndValidation) {
  const auto ini = config::IniFile::FromString(
      "[u]\norder = 4\nmin_period_s = 60\nmax_period_s = 86400\nfirst_bin = 1\nlast_bin = 99\n", "u.ini");
  const auto o = config::LoadOptions<UniformOptions>(ini.Section("u"));
  EXPECT_EQ(o.order, 4);
  EXPECT_EQ(o.min_period_s, 60.0);
  EXPECT_EQ(o.max_period_s, 86400.0);
  EXPECT_EQ(o.last_bin, 99);
  const auto bad = config::IniFile::FromString("[u]\nmin_period_s = 10\nmax_period_s = 5\n", "u.ini");
  EXPECT_THROW(config::LoadOptions<UniformOptions>(bad.Section("u")), ConfigError);
  const auto neg = config::IniFile::FromString("[u]\norder = -1\n", "u.ini");
  EXPECT_THROW(config::LoadOptions<UniformOptions>(neg.Section("u")), ConfigError);
  UniformOptions in_code;
  in_code.first_bin = 9;
  in_code.last_bin = 3;
  EXPECT_TRUE(in_code.Validate().has_value());
  EXPECT_THROW(UniformModel(0, 1, in_code), std::invalid_argument);
  EXPECT_THROW(UniformModel(0, 0, {}), std::invalid_argument);
  EXPECT_THROW(UniformModel(std::nan(""), 1, {}), std::invalid_argument);
}

// Byte offsets in the layout of a model with one component.
constexpr size_t kAtDt = 9, kAtN = 17, kAtBlock = 18, kAtOrder = 19, kAtGain = 38, kAtCount = 46,
                 kAtPeriod = 47, kAtAmp = 55, kAtPhase = 63, kAtOutliers = 71;

TEST(UniformModel, DeserializeValidatesEverything) {
  std::vector<S> s(200, S::kZero);
  for (size_t i = 0; i < 200; ++i) s[i] = (i % 50) < 20 ? S::kOne : S::kZero;
  s[7] = S::kZero;  // one outlier interval
  s[120] = S::kUnknown;
  UniformOptions o;
  o.order = 1;
  const UniformModel m = UniformModel::Fit(0, 1, s, o);
  ASSERT_EQ(m.components().size(), 1u);
  ByteWriter w;
  m.Serialize(w);
  const std::vector<uint8_t> good(w.bytes().begin(), w.bytes().end());
  ASSERT_EQ(good[kAtN], 0xc8);  // VarU64 200 = 0xc8 0x01
  auto load = [](const std::vector<uint8_t>& bytes) {
    ByteReader r(bytes, "model");
    UniformModel back = UniformModel::Deserialize(r);
    r.ExpectEnd();
    return back;
  };
  ASSERT_NO_THROW(load(good));
  auto with_f64 = [&](size_t at, double v) {
    auto b = good;
    std::memcpy(b.data() + at + 1, &v, 8);  // +1: VarU64 200 takes two bytes
    return b;
  };
  auto with_u8 = [&](size_t at, uint8_t v) {
    auto b = good;
    b[at] = v;
    return b;
  };
  EXPECT_THROW(load(with_u8(0, 2)), DataError);  // version
  {
    auto b = good;
    const double zero = 0.0;
    std::memcpy(b.data() + kAtDt, &zero, 8);
    EXPECT_THROW(load(b), DataError);  // dt
  }
  EXPECT_THROW(load(with_u8(kAtBlock + 1, 3)), DataError);   // block 2^3
  EXPECT_THROW(load(with_u8(kAtOrder + 1, 0)), DataError);   // order 0 < 1 component
  EXPECT_THROW(load(with_f64(kAtGain, 1.5)), DataError);
  EXPECT_THROW(load(with_f64(kAtPeriod, 0.0)), DataError);
  EXPECT_THROW(load(with_f64(kAtPeriod, std::numeric_limits<double>::infinity())), DataError);
  EXPECT_THROW(load(with_f64(kAtAmp, -0.1)), DataError);
  EXPECT_THROW(load(with_f64(kAtAmp, std::nan(""))), DataError);
  EXPECT_THROW(load(with_f64(kAtPhase, -kPi)), DataError);
  EXPECT_THROW(load(with_u8(kAtCount + 1, 200)), DataError);  // count beyond the bytes
  EXPECT_THROW(load(std::vector<uint8_t>(good.begin(), good.end() - 1)), DataError);  // truncated
  {
    auto b = good;
    b.push_back(0);
    EXPECT_THROW(load(b), DataError);  // trailing byte (ExpectEnd)
  }
  {
    auto b = good;
    b[kAtOutliers + 2] = 0x7f;  // first outlier boundary moved far: beyond N or out of order
    EXPECT_THROW(load(b), DataError);
  }
  {
    // A state change inside the gap: move the gap to cover an outlier boundary.
    auto b = good;
    const size_t gaps_at = b.size() - 4;  // gaps: count 2, 120, 0 (two bytes each? no: 1 byte each)
    ASSERT_EQ(b[gaps_at + 1], 2);
    b[gaps_at + 2] = 6;  // gap [6, 8) covers the outlier at 7
    b[gaps_at + 3] = 1;
    EXPECT_THROW(load(std::vector<uint8_t>(b.begin() + 0, b.end())), DataError);
  }
}

}  // namespace
}  // namespace evermap::spectral
