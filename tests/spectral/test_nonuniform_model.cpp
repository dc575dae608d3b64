#include "evermap/spectral/nonuniform_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "signal_constants.h"

namespace evermap::spectral {
namespace {

using namespace evermap::spectral::testing;

// Irregular sample times: exponential gaps with mean `mean_gap_s`.
std::vector<double> IrregularTimes(double duration_s, double mean_gap_s, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> gap(1.0 / mean_gap_s);
  std::vector<double> t;
  for (double x = gap(rng); x < duration_s; x += gap(rng)) t.push_back(kT0 + x);
  return t;
}

// 1 while the time of day is in [from_h, to_h).
double DailySquare(double t, double from_h, double to_h) {
  const double h = std::fmod(t - kT0, kDay) / 3600.0;
  return (h >= from_h && h < to_h) ? 1.0 : 0.0;
}

std::vector<TimedSample> Sample(const std::vector<double>& times, auto&& f) {
  std::vector<TimedSample> s;
  for (double t : times) s.push_back({t, f(t)});
  return s;
}

void ExpectSameModel(const NonUniformModel& a, const NonUniformModel& b, double tol) {
  ASSERT_EQ(a.sample_count(), b.sample_count());
  EXPECT_NEAR(a.gain(), b.gain(), tol);
  const SpectralSums x = a.sums(), y = b.sums();
  for (size_t c = 0; c < a.candidates().size(); ++c) {
    EXPECT_NEAR(x.s0_re[c], y.s0_re[c], tol * static_cast<double>(x.count));
    EXPECT_NEAR(x.s1_im[c], y.s1_im[c], tol * static_cast<double>(x.count));
  }
  ASSERT_EQ(a.components().size(), b.components().size());
  for (size_t i = 0; i < a.components().size(); ++i) {
    EXPECT_EQ(a.components()[i].period_s, b.components()[i].period_s);
    EXPECT_NEAR(a.components()[i].amplitude, b.components()[i].amplitude, tol);
  }
  for (double t = kT0; t < kT0 + 4 * kWeek; t += 3777.0) {
    EXPECT_NEAR(a.EstimateRaw(t), b.EstimateRaw(t), tol);
  }
}

TEST(NonUniformModel, IncrementalEqualsBatch) {
  const auto samples = Sample(IrregularTimes(3 * kWeek, 700, 1),
                              [](double t) { return DailySquare(t, 8, 17.5); });
  NonUniformOptions o;
  o.order = 4;
  o.extra_periods_s = {kDay * 1.1, 3 * kDay};
  NonUniformModel batch(o), single(o), chunks(o);
  batch.Add(samples);
  for (const TimedSample& s : samples) single.Add(s.t_s, s.value);
  std::mt19937_64 rng(2);
  for (size_t i = 0; i < samples.size();) {
    const size_t n = std::min<size_t>(samples.size() - i, rng() % 40);
    chunks.Add(std::span(samples).subspan(i, n));
    i += n;
  }
  ExpectSameModel(batch, single, 1e-9);
  ExpectSameModel(batch, chunks, 1e-9);
  EXPECT_EQ(batch.t0_s(), samples[0].t_s);
}

TEST(NonUniformModel, RecoversDailySquareWave) {
  NonUniformModel m(NonUniformOptions{}, kT0);
  m.Add(Sample(IrregularTimes(3 * kWeek, 600, 3), [](double t) { return DailySquare(t, 9, 17); }));
  ASSERT_FALSE(m.components().empty());
  EXPECT_DOUBLE_EQ(m.components()[0].period_s, kDay);
  // Centre of the "on" interval (13:00) is the phase of the fundamental.
  EXPECT_NEAR(m.components()[0].phase_rad, 2 * kPi * 13.0 / 24.0 - 2 * kPi, 0.05);
  EXPECT_NEAR(m.gain(), 8.0 / 24.0, 0.02);
  EXPECT_TRUE(m.State(kT0 + 10 * kDay + 12 * 3600));
  EXPECT_FALSE(m.State(kT0 + 10 * kDay + 3 * 3600));
}

TEST(NonUniformModel, RecoversWeeklySquareWave) {
  // On during the first two days of every week.
  const auto weekly = [](double t) { return std::fmod(t - kT0, kWeek) < 2 * kDay ? 1.0 : 0.0; };
  NonUniformModel m(NonUniformOptions{}, kT0);
  m.Add(Sample(IrregularTimes(4 * kWeek, 900, 4), weekly));
  ASSERT_FALSE(m.components().empty());
  EXPECT_DOUBLE_EQ(m.components()[0].period_s, kWeek);
  EXPECT_NEAR(m.components()[0].phase_rad, 2 * kPi * 1.0 / 7.0, 0.05);
  EXPECT_TRUE(m.State(kT0 + 5 * kWeek + kDay));
  EXPECT_FALSE(m.State(kT0 + 5 * kWeek + 4 * kDay));
}

TEST(NonUniformModel, RecoversSumOfSinusoidsFromProbabilities) {
  const auto p = [](double t) {
    const double dt = t - kT0;
    return 0.5 + 0.3 * std::cos(2 * kPi * dt / kDay - 0.7) +
           0.15 * std::cos(2 * kPi * dt / (kWeek / 21) + 1.2);
  };
  NonUniformOptions o;
  o.order = 2;
  NonUniformModel m(o, kT0);
  m.Add(Sample(IrregularTimes(3 * kWeek, 300, 5), p));
  ASSERT_EQ(m.components().size(), 2u);
  EXPECT_DOUBLE_EQ(m.components()[0].period_s, kDay);
  EXPECT_NEAR(m.components()[0].amplitude, 0.3, 0.01);
  EXPECT_NEAR(m.components()[0].phase_rad, 0.7, 0.02);
  EXPECT_DOUBLE_EQ(m.components()[1].period_s, kWeek / 21);
  EXPECT_NEAR(m.components()[1].amplitude, 0.15, 0.01);
  EXPECT_NEAR(m.components()[1].phase_rad, -1.2, 0.03);
  EXPECT_NEAR(m.gain(), 0.5, 0.005);
}

TEST(NonUniformModel, GapsDoNotBias) {
  // Observed only 04:00-22:00 and never on days 3-6 and 10-12; the state is
  // on 09:00-17:00. The mean over the actual samples is 8/18, far from the
  // 8/24 of the whole day, yet the daily period and its phase are recovered.
  std::vector<TimedSample> samples;
  for (double t : IrregularTimes(3 * kWeek, 300, 6)) {
    const double h = std::fmod(t - kT0, kDay) / 3600.0;
    const int day = static_cast<int>((t - kT0) / kDay);
    if (h < 4 || h >= 22 || (day >= 3 && day <= 6) || (day >= 10 && day <= 12)) continue;
    samples.push_back({t, DailySquare(t, 9, 17)});
  }
  NonUniformModel m(NonUniformOptions{}, kT0);
  m.Add(samples);
  double mean = 0;
  for (const TimedSample& s : samples) mean += s.value;
  mean /= static_cast<double>(samples.size());
  EXPECT_NEAR(m.gain(), mean, 1e-12);
  EXPECT_NEAR(mean, 8.0 / 18.0, 0.02);
  // The window (18 of 24 hours) makes the 12 h harmonic of the square wave
  // as strong as the fundamental; the daily component is among the two
  // kept, with the phase of the 13:00 centre.
  ASSERT_EQ(m.components().size(), 2u);
  const auto daily = std::ranges::find(m.components(), kDay, &Component::period_s);
  ASSERT_NE(daily, m.components().end());
  EXPECT_NEAR(daily->phase_rad, 2 * kPi * 13.0 / 24.0 - 2 * kPi, 0.05);
  // Predictions inside the observed hours match the state.
  int wrong = 0, total = 0;
  for (double t = kT0 + 21 * kDay; t < kT0 + 28 * kDay; t += 1800) {
    const double h = std::fmod(t - kT0, kDay) / 3600.0;
    if (h < 4.5 || h >= 21.5) continue;
    ++total;
    wrong += m.State(t) != (DailySquare(t, 9, 17) > 0.5);
  }
  EXPECT_LT(wrong, total / 10);
}

TEST(NonUniformModel, LongMissingStretchesDoNotBias) {
  // Nothing on days 2-6 and 10-15 (8 of 21 days seen): same period, phase
  // and gain as a full record.
  std::vector<TimedSample> samples;
  for (double t : IrregularTimes(3 * kWeek, 300, 16)) {
    const int day = static_cast<int>((t - kT0) / kDay);
    if ((day >= 2 && day <= 6) || (day >= 10 && day <= 15)) continue;
    samples.push_back({t, DailySquare(t, 6, 12)});
  }
  NonUniformModel m(NonUniformOptions{}, kT0);
  m.Add(samples);
  double mean = 0;
  for (const TimedSample& s : samples) mean += s.value;
  EXPECT_NEAR(m.gain(), mean / static_cast<double>(samples.size()), 1e-12);
  EXPECT_NEAR(m.gain(), 0.25, 0.02);
  ASSERT_FALSE(m.components().empty());
  EXPECT_DOUBLE_EQ(m.components()[0].period_s, kDay);
  EXPECT_NEAR(m.components()[0].phase_rad, 2 * kPi * 9.0 / 24.0, 0.05);
  EXPECT_NEAR(m.components()[0].amplitude, 2 / kPi * std::sin(kPi / 4), 0.03);
}

TEST(NonUniformModel, UniformSamplesMatchDirectDft) {
  // Two weeks every 10 minutes: period T/k is DFT bin m = 2k of N = 2016.
  const size_t n = 2016;
  std::vector<TimedSample> samples;
  for (size_t i = 0; i < n; ++i) {
    const double t = kT0 + 600.0 * static_cast<double>(i);
    samples.push_back({t, DailySquare(t, 7, 19) * (std::fmod(t - kT0, kWeek) < 5 * kDay)});
  }
  NonUniformOptions o;
  o.order = 5;
  NonUniformModel m(o, kT0);
  m.Add(samples);
  std::vector<std::complex<double>> x(n);
  for (size_t k = 0; k < n; ++k) {
    for (size_t i = 0; i < n; ++i) {
      x[k] += samples[i].value *
              std::polar(1.0, -2 * kPi * static_cast<double>((k * i) % n) / static_cast<double>(n));
    }
  }
  const double nn = static_cast<double>(n);
  EXPECT_NEAR(m.gain(), x[0].real() / nn, 1e-12);
  for (const Component& c : m.components()) {
    const size_t bin = static_cast<size_t>(std::lround(2 * kWeek / c.period_s));
    EXPECT_NEAR(c.amplitude, 2 * std::abs(x[bin]) / nn, 1e-9);
    EXPECT_NEAR(std::remainder(c.phase_rad + std::arg(x[bin]), 2 * kPi), 0.0, 1e-9);
  }
  // The FFT model: the 5 largest even bins in 2..168 (candidates T/1..T/84).
  std::vector<size_t> bins;
  for (size_t b = 2; b <= 168; b += 2) bins.push_back(b);
  std::stable_sort(bins.begin(), bins.end(),
                   [&](size_t a, size_t b) { return std::abs(x[a]) > std::abs(x[b]); });
  for (double t = kT0; t < kT0 + 3 * kWeek; t += 1234.5) {
    double p = x[0].real() / nn;
    for (size_t i = 0; i < 5; ++i) {
      const double w = 2 * kPi * static_cast<double>(bins[i]) * (t - kT0) / (600.0 * nn);
      p += 2 * std::abs(x[bins[i]]) / nn * std::cos(w + std::arg(x[bins[i]]));
    }
    EXPECT_NEAR(m.EstimateRaw(t), p, 1e-9);
  }
}

TEST(NonUniformModel, PeriodUsedOnlyAfterOneAndAHalfSpans) {
  const auto weekly = [](double t) { return std::fmod(t - kT0, kWeek) < 3 * kDay ? 1.0 : 0.0; };
  NonUniformOptions o;
  o.order = 1;
  NonUniformModel m(o, kT0);
  m.Add(Sample(IrregularTimes(1.4 * kWeek, 600, 7), weekly));
  ASSERT_EQ(m.components().size(), 1u);
  EXPECT_NE(m.components()[0].period_s, kWeek);  // span 1.4 weeks < 1.5
  EXPECT_LE(m.components()[0].period_s, m.span_s() / 1.5);
  std::vector<TimedSample> more;
  for (double t = kT0 + 1.4 * kWeek; t < kT0 + 1.6 * kWeek; t += 600) more.push_back({t, weekly(t)});
  m.Add(more);
  EXPECT_GE(m.span_s(), 1.5 * kWeek);
  EXPECT_EQ(m.components()[0].period_s, kWeek);
}

TEST(NonUniformModel, RejectsBadSamplesAtomically) {
  NonUniformModel m(NonUniformOptions{}, kT0);
  m.Add(kT0, 0.25);
  const std::vector<double> t{kT0 + 1, kT0 + 2}, v{0.5, 1.5};
  EXPECT_THROW(m.Add(t, v), DataError);
  EXPECT_THROW(m.Add(kT0, std::nan("")), DataError);
  EXPECT_THROW(m.Add(INFINITY, 0.0), DataError);
  EXPECT_THROW(m.Add(t, std::vector<double>{0.5}), DataError);
  EXPECT_EQ(m.sample_count(), 1u);
  EXPECT_DOUBLE_EQ(m.gain(), 0.25);
}

TEST(NonUniformModel, SaveLoadContinueEqualsNeverSaving) {
  NonUniformOptions o;
  o.order = 3;
  o.extra_periods_s = {12345.0};
  const auto all = Sample(IrregularTimes(3 * kWeek, 500, 8),
                          [](double t) { return 0.3 + 0.7 * DailySquare(t, 10, 14); });
  const size_t half = all.size() / 2;
  NonUniformModel never(o);
  never.Add(std::span(all).first(half));
  ByteWriter w;
  never.Serialize(w);
  ByteReader r(w.bytes(), "model");
  NonUniformModel loaded = NonUniformModel::Deserialize(r);
  r.ExpectEnd();
  never.Add(std::span(all).subspan(half));
  loaded.Add(std::span(all).subspan(half));
  ByteWriter a, b;
  never.Serialize(a);
  loaded.Serialize(b);
  EXPECT_TRUE(std::ranges::equal(a.bytes(), b.bytes()));
  ExpectSameModel(never, loaded, 0.0);
}

TEST(NonUniformModel, DeserializeRejectsEveryTruncationAndCorruption) {
  NonUniformOptions o;
  o.harmonics = 6;
  o.extra_periods_s = {5000.0};
  NonUniformModel m(o, kT0);
  m.Add(Sample(IrregularTimes(2 * kWeek, 3000, 9), [](double t) { return DailySquare(t, 8, 20); }));
  ByteWriter w;
  m.Serialize(w);
  const std::vector<uint8_t> bytes(w.bytes().begin(), w.bytes().end());
  for (size_t len = 0; len < bytes.size(); ++len) {
    ByteReader r(std::span<const uint8_t>(bytes).first(len), "truncated");
    EXPECT_THROW(NonUniformModel::Deserialize(r), DataError) << "length " << len;
  }
  const auto corrupt = [&](size_t at, auto value) {
    std::vector<uint8_t> b = bytes;
    std::memcpy(b.data() + at, &value, sizeof value);
    ByteReader r(b, "corrupt");
    EXPECT_THROW(NonUniformModel::Deserialize(r), DataError) << "at " << at;
  };
  corrupt(0, uint8_t{2});               // version
  corrupt(1, std::nan(""));             // base period
  corrupt(1, -5.0);                     // base period
  corrupt(9, uint8_t{0x7f});            // harmonics far above kMaxHarmonics? (127 ok) → sums
  corrupt(11, -1.0);                    // extra period
  const size_t sum_at = bytes.size() - 4 * 8 * 7 - 24;
  corrupt(sum_at, 1e9);                 // value sum > count
  corrupt(sum_at + 8, 1.0e300);         // min_dt > max_dt
  corrupt(sum_at + 24, 1e12);           // |S0| > count
  corrupt(bytes.size() - 8, std::nan(""));
}

TEST(NonUniformOptions, FromConfigAndValidate) {
  const auto ini = config::IniFile::FromString(
      "[m]\nbase_period_s = 86400\nharmonics = 10\nextra_periods_s = 3600, 7200\norder = 3\n"
      "min_span_periods = 2\n",
      "test.ini");
  const auto o = config::LoadOptions<NonUniformOptions>(ini.Section("m"));
  EXPECT_EQ(o.base_period_s, 86400);
  EXPECT_EQ(o.harmonics, 10);
  EXPECT_EQ(o.extra_periods_s, (std::vector<double>{3600, 7200}));
  EXPECT_EQ(o.order, 3);
  EXPECT_EQ(o.min_span_periods, 2);
  EXPECT_EQ(CandidateSet(o).size(), 12u);
  const auto bad = config::IniFile::FromString("[m]\nextra_periods_s = 3600, -1\n", "bad.ini");
  EXPECT_THROW(config::LoadOptions<NonUniformOptions>(bad.Section("m")), ConfigError);
  NonUniformOptions x;
  x.base_period_s = 0;
  EXPECT_TRUE(x.Validate().has_value());
  EXPECT_THROW(NonUniformModel{x}, ConfigError);
  EXPECT_FALSE(NonUniformOptions{}.Validate().has_value());
}

}  // namespace
}  // namespace evermap::spectral
