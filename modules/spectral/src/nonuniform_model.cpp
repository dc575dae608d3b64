#include "evermap/spectral/nonuniform_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/option_table.h"
#include "evermap/core/options.h"

namespace evermap::spectral {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kNegligibleAmplitude = 1e-9;
constexpr uint8_t kFormatVersion = 1;

// 2π·frac(dt/period): the angle reduced to [0, 2π) before the sincos, so a
// large dt does not cost precision.
inline double ReducedAngle(double dt_s, double period_s) {
  const double r = dt_s - period_s * std::floor(dt_s / period_s);
  return kTwoPi * (r / period_s);
}

// The harmonic kernel runs the rotation recurrence z_{k+1} = z_k·z_1 across
// k = 1..K for kVecs·(vector width) samples side by side: every lane is one
// sample, so the recurrences of different samples vectorise and their
// dependency chains overlap. Lane sums go to per-(k, lane) accumulators that
// are reduced once per call. GCC/Clang vector extensions; an AVX2+FMA
// instantiation is picked at run time when the CPU has it.
using V2 = double __attribute__((vector_size(16)));
#if defined(__x86_64__) && defined(__GNUC__)
#define EVERMAP_HAVE_AVX2_KERNEL 1
using V4 = double __attribute__((vector_size(32)));
#endif

struct KernelArgs {
  const double* dts;
  const double* values;
  size_t n;
  size_t harmonics;
  double base_period_s;
  double* sums[4];  // s0_re, s0_im, s1_re, s1_im (arrays of K)
};

template <class V, int kVecs>
[[gnu::always_inline]] inline void HarmonicKernel(const KernelArgs& a) {
  constexpr size_t kW = sizeof(V) / sizeof(double);
  constexpr size_t kLanes = kW * kVecs;
  const size_t kc = a.harmonics;
  // acc[(q·K + k)·kVecs + v]: quantity q, harmonic k, vector v.
  // Over-allocated and aligned by hand (std::vector<V> need not honour V's
  // 32-byte alignment when this is compiled for a wider target than its
  // allocator). GCC vector types may alias their element type.
  std::vector<double> storage(4 * kc * kLanes + kW, 0.0);
  const size_t misalign = reinterpret_cast<uintptr_t>(storage.data()) % sizeof(V);
  V* const acc = reinterpret_cast<V*>(storage.data() + (misalign ? (sizeof(V) - misalign) / 8 : 0));
  for (size_t start = 0; start < a.n; start += kLanes) {
    const size_t m = std::min(kLanes, a.n - start);
    alignas(64) double br[kLanes], bi[kLanes], vv[kLanes];
    for (size_t j = 0; j < kLanes; ++j) {
      if (j < m) {
        const double angle = ReducedAngle(a.dts[start + j], a.base_period_s);
        br[j] = std::cos(angle);
        bi[j] = std::sin(angle);
        vv[j] = a.values[start + j];
      } else {  // a zero phasor stays zero: padding lanes add nothing
        br[j] = bi[j] = vv[j] = 0.0;
      }
    }
    V bre[kVecs], bim[kVecs], val[kVecs], zr[kVecs], zi[kVecs];
    for (int v = 0; v < kVecs; ++v) {
      std::memcpy(&bre[v], br + v * kW, sizeof(V));
      std::memcpy(&bim[v], bi + v * kW, sizeof(V));
      std::memcpy(&val[v], vv + v * kW, sizeof(V));
      zr[v] = bre[v];
      zi[v] = bim[v];
    }
    V* a0r = acc;
    V* a0i = a0r + kc * kVecs;
    V* a1r = a0i + kc * kVecs;
    V* a1i = a1r + kc * kVecs;
    for (size_t k = 0; k < kc; ++k) {
      for (int v = 0; v < kVecs; ++v) {
        const size_t i = k * kVecs + static_cast<size_t>(v);
        a0r[i] += zr[v];
        a0i[i] += zi[v];
        a1r[i] += val[v] * zr[v];
        a1i[i] += val[v] * zi[v];
        const V nr = zr[v] * bre[v] - zi[v] * bim[v];
        const V ni = zr[v] * bim[v] + zi[v] * bre[v];
        zr[v] = nr;
        zi[v] = ni;
      }
    }
  }
  for (size_t q = 0; q < 4; ++q) {
    for (size_t k = 0; k < kc; ++k) {
      double total = 0.0;
      for (int v = 0; v < kVecs; ++v) {
        const V x = acc[(q * kc + k) * kVecs + static_cast<size_t>(v)];
        for (size_t j = 0; j < kW; ++j) total += x[j];
      }
      a.sums[q][k] += total;
    }
  }
}

void KernelDefault(const KernelArgs& a) { HarmonicKernel<V2, 3>(a); }
#ifdef EVERMAP_HAVE_AVX2_KERNEL
__attribute__((target("avx2,fma"))) void KernelAvx2(const KernelArgs& a) {
  HarmonicKernel<V4, 2>(a);
}
#endif

// Adds Σ e^{ikω1·dt} and Σ s·e^{ikω1·dt} for k = 1..K of samples [0, n).
void AccumulateHarmonics(const double* dts, const double* values, size_t n, int harmonics,
                         double base_period_s, double* s0_re, double* s0_im, double* s1_re,
                         double* s1_im) {
  if (harmonics <= 0 || n == 0) return;
  const KernelArgs args{dts, values, n, static_cast<size_t>(harmonics), base_period_s,
                        {s0_re, s0_im, s1_re, s1_im}};
#ifdef EVERMAP_HAVE_AVX2_KERNEL
  static const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (has_avx2) return KernelAvx2(args);
#endif
  KernelDefault(args);
}

std::string Num(double v) { return config::FormatNumber(v); }

}  // namespace

namespace {
const config::OptionTable<NonUniformOptions>& NonUniformTable() {
  using O = NonUniformOptions;
  using config::Range;
  static const config::OptionTable<O> table = {
      config::Number("base_period_s", &O::base_period_s, Range::Positive()),
      config::Integer("harmonics", &O::harmonics, Range::Closed(0, kMaxHarmonics)),
      config::Numbers("extra_periods_s", &O::extra_periods_s, Range::Positive()),
      config::Integer("order", &O::order, Range::Closed(0, kMaxOrder)),
      config::Number("min_span_periods", &O::min_span_periods, Range::Closed(0, 1e6)),
  };
  return table;
}
}  // namespace

NonUniformOptions NonUniformOptions::FromConfig(const config::IniSection& section) {
  return config::ReadOptions(section, NonUniformTable());
}

std::optional<std::string> NonUniformOptions::Validate() const {
  return config::ValidateOptions(*this, NonUniformTable())
      .Check(extra_periods_s.size() <= static_cast<size_t>(kMaxExtraPeriods), "extra_periods_s",
             extra_periods_s.size(),
             "must list at most " + std::to_string(kMaxExtraPeriods) + " periods")
      .Error();
}

CandidateSet::CandidateSet(const NonUniformOptions& options)
    : harmonics_(options.harmonics), base_period_s_(options.base_period_s) {
  periods_.reserve(static_cast<size_t>(options.harmonics) + options.extra_periods_s.size());
  for (int k = 1; k <= options.harmonics; ++k) periods_.push_back(options.base_period_s / k);
  periods_.insert(periods_.end(), options.extra_periods_s.begin(), options.extra_periods_s.end());
}

void CandidateSet::Phasors(double dt_s, double* cos_out, double* sin_out) const {
  const size_t k_count = static_cast<size_t>(harmonics_);
  if (k_count > 0) {
    const double angle = ReducedAngle(dt_s, base_period_s_);
    const double br = std::cos(angle), bi = std::sin(angle);
    double zr = br, zi = bi;
    for (size_t k = 0; k < k_count; ++k) {
      cos_out[k] = zr;
      sin_out[k] = zi;
      const double nr = zr * br - zi * bi;
      zi = zr * bi + zi * br;
      zr = nr;
    }
  }
  for (size_t c = k_count; c < periods_.size(); ++c) {
    const double angle = ReducedAngle(dt_s, periods_[c]);
    cos_out[c] = std::cos(angle);
    sin_out[c] = std::sin(angle);
  }
}

std::vector<IndexedComponent> SelectComponents(const CandidateSet& candidates,
                                               const SpectralSums& sums, int order,
                                               double min_span_periods) {
  std::vector<IndexedComponent> out;
  if (order <= 0 || sums.count == 0) return out;
  const double n = static_cast<double>(sums.count);
  const double mean = sums.sum / n;
  struct Scored {
    double mag2;
    uint32_t index;
    double re, im;
  };
  std::vector<Scored> eligible;
  const std::span<const double> periods = candidates.periods_s();
  for (size_t c = 0; c < periods.size(); ++c) {
    if (!(sums.span_s >= min_span_periods * periods[c])) continue;
    const double re = sums.s1_re[c] - mean * sums.s0_re[c];
    const double im = sums.s1_im[c] - mean * sums.s0_im[c];
    const double mag2 = re * re + im * im;
    if (!(std::sqrt(mag2) * 2.0 / n > kNegligibleAmplitude)) continue;
    eligible.push_back({mag2, static_cast<uint32_t>(c), re, im});
  }
  const size_t keep = std::min(eligible.size(), static_cast<size_t>(order));
  std::partial_sort(eligible.begin(), eligible.begin() + static_cast<std::ptrdiff_t>(keep),
                    eligible.end(), [](const Scored& a, const Scored& b) {
                      return a.mag2 != b.mag2 ? a.mag2 > b.mag2 : a.index < b.index;
                    });
  out.reserve(keep);
  for (size_t i = 0; i < keep; ++i) {
    out.push_back({eligible[i].index, 2.0 * eligible[i].re / n, 2.0 * eligible[i].im / n});
  }
  return out;
}

NonUniformModel::NonUniformModel(NonUniformOptions options, std::optional<double> t0_s)
    : options_(std::move(options)) {
  config::ThrowIfInvalid(options_, "non-uniform spectral model options");
  if (t0_s && !std::isfinite(*t0_s)) {
    throw ConfigError("non-uniform spectral model: t0 = " + Num(*t0_s) + ": must be finite");
  }
  candidates_ = CandidateSet(options_);
  t0_s_ = t0_s;
  const size_t c = candidates_.size();
  s0_re_.assign(c, 0.0);
  s0_im_.assign(c, 0.0);
  s1_re_.assign(c, 0.0);
  s1_im_.assign(c, 0.0);
}

void NonUniformModel::Add(double t_s, double value) { AddChecked(&t_s, &value, 1); }

void NonUniformModel::Add(std::span<const TimedSample> samples) {
  if (samples.empty()) return;
  std::vector<double> t(samples.size()), v(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    t[i] = samples[i].t_s;
    v[i] = samples[i].value;
  }
  AddChecked(t.data(), v.data(), samples.size());
}

void NonUniformModel::Add(std::span<const double> t_s, std::span<const double> values) {
  if (t_s.size() != values.size()) {
    throw DataError("non-uniform spectral model: " + std::to_string(t_s.size()) + " times but " +
                    std::to_string(values.size()) + " values");
  }
  if (t_s.empty()) return;
  AddChecked(t_s.data(), values.data(), t_s.size());
}

void NonUniformModel::AddChecked(const double* t_s, const double* values, size_t n) {
  const double t0 = t0_s_ ? *t0_s_ : t_s[0];
  std::vector<double> dts(n), vals(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = t_s[i];
    const double v = values[i];
    const double dt = t - t0;
    if (!std::isfinite(t) || !std::isfinite(dt)) {
      throw DataError("non-uniform spectral model: sample " + std::to_string(i) + ": time " +
                      Num(t) + " is not finite (relative to t0 = " + Num(t0) + ")");
    }
    if (!(v >= 0.0 && v <= 1.0)) {
      throw DataError("non-uniform spectral model: sample " + std::to_string(i) + ": value " +
                      Num(v) + " is not in [0, 1]");
    }
    dts[i] = dt;
    vals[i] = v;
  }
  if (!t0_s_) t0_s_ = t0;
  double lo = count_ ? min_dt_ : dts[0];
  double hi = count_ ? max_dt_ : dts[0];
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    lo = std::min(lo, dts[i]);
    hi = std::max(hi, dts[i]);
    sum += vals[i];
  }
  const int k_count = candidates_.harmonics();
  AccumulateHarmonics(dts.data(), vals.data(), n, k_count, candidates_.base_period_s(),
                      s0_re_.data(), s0_im_.data(), s1_re_.data(), s1_im_.data());
  const std::span<const double> periods = candidates_.periods_s();
  for (size_t c = static_cast<size_t>(k_count); c < periods.size(); ++c) {
    double r0 = 0, i0 = 0, r1 = 0, i1 = 0;
    for (size_t i = 0; i < n; ++i) {
      const double angle = ReducedAngle(dts[i], periods[c]);
      const double co = std::cos(angle), si = std::sin(angle);
      r0 += co;
      i0 += si;
      r1 += vals[i] * co;
      i1 += vals[i] * si;
    }
    s0_re_[c] += r0;
    s0_im_[c] += i0;
    s1_re_[c] += r1;
    s1_im_[c] += i1;
  }
  count_ += n;
  sum_ += sum;
  min_dt_ = lo;
  max_dt_ = hi;
  Refit();
}

void NonUniformModel::SetOrder(int order) {
  NonUniformOptions o = options_;
  o.order = order;
  config::ThrowIfInvalid(o, "non-uniform spectral model options");
  options_.order = order;
  Refit();
}

SpectralSums NonUniformModel::sums() const {
  return {count_,        sum_,          span_s(),      s0_re_.data(),
          s0_im_.data(), s1_re_.data(), s1_im_.data()};
}

void NonUniformModel::Refit() {
  indexed_ = SelectComponents(candidates_, sums(), options_.order, options_.min_span_periods);
  components_.clear();
  const std::span<const double> periods = candidates_.periods_s();
  for (const IndexedComponent& c : indexed_) {
    components_.push_back({periods[c.candidate], std::hypot(c.re, c.im), std::atan2(c.im, c.re)});
  }
}

double NonUniformModel::EstimateRaw(double t_s) const {
  const double dt = t_s - (t0_s_ ? *t0_s_ : t_s);
  double p = gain();
  const std::span<const double> periods = candidates_.periods_s();
  for (const IndexedComponent& c : indexed_) {
    const double angle = ReducedAngle(dt, periods[c.candidate]);
    p += c.re * std::cos(angle) + c.im * std::sin(angle);
  }
  return p;
}

void WriteCandidateOptions(ByteWriter& w, const NonUniformOptions& o) {
  w.F64(o.base_period_s);
  w.VarU64(static_cast<uint64_t>(o.harmonics));
  w.F64Vector(o.extra_periods_s);
}

void ReadCandidateOptions(ByteReader& r, std::string_view what, NonUniformOptions& o) {
  o.base_period_s = r.F64();
  const uint64_t harmonics = r.VarU64();
  if (harmonics > static_cast<uint64_t>(kMaxHarmonics)) {
    r.Fail(std::string(what) + ": harmonics " + std::to_string(harmonics) +
           " above the maximum " + std::to_string(kMaxHarmonics));
  }
  o.harmonics = static_cast<int>(harmonics);
  o.extra_periods_s = r.F64Vector("extra periods");
}

void NonUniformModel::Serialize(ByteWriter& w) const {
  w.U8(kFormatVersion);
  WriteCandidateOptions(w, options_);
  w.VarU64(static_cast<uint64_t>(options_.order));
  w.F64(options_.min_span_periods);
  w.Bool(t0_s_.has_value());
  if (t0_s_) w.F64(*t0_s_);
  w.VarU64(count_);
  if (count_ == 0) return;
  w.F64(sum_);
  w.F64(min_dt_);
  w.F64(max_dt_);
  w.F64Array(s0_re_);
  w.F64Array(s0_im_);
  w.F64Array(s1_re_);
  w.F64Array(s1_im_);
}

NonUniformModel NonUniformModel::Deserialize(ByteReader& r) {
  const size_t start = r.offset();
  const uint8_t version = r.U8();
  if (version != kFormatVersion) {
    r.FailAt(start, "non-uniform model: unsupported version " + std::to_string(version));
  }
  NonUniformOptions o;
  ReadCandidateOptions(r, "non-uniform model", o);
  const uint64_t order = r.VarU64();
  if (order > static_cast<uint64_t>(kMaxOrder)) {
    r.Fail("non-uniform model: order " + std::to_string(order) + " above the maximum");
  }
  o.order = static_cast<int>(order);
  o.min_span_periods = r.F64();
  if (auto error = o.Validate()) r.Fail("non-uniform model options: " + *error);
  std::optional<double> t0;
  if (r.Bool()) {
    t0 = r.F64();
    if (!std::isfinite(*t0)) r.Fail("non-uniform model: t0 is not finite");
  }
  NonUniformModel m(o, t0);
  m.count_ = r.VarU64();
  if (m.count_ == 0) return m;
  if (!t0) r.Fail("non-uniform model: samples but no t0");
  const size_t c = m.candidates_.size();
  if (r.remaining() < 24 + 32 * c) {
    r.Fail("non-uniform model: truncated: need " + std::to_string(24 + 32 * c) +
           " bytes of sums, " + std::to_string(r.remaining()) + " remain");
  }
  m.sum_ = r.F64();
  m.min_dt_ = r.F64();
  m.max_dt_ = r.F64();
  const double n = static_cast<double>(m.count_);
  const double slack = 1e-6 * n + 1e-6;
  if (!(m.sum_ >= 0.0 && m.sum_ <= n + slack)) {
    r.Fail("non-uniform model: value sum " + Num(m.sum_) + " not in [0, count]");
  }
  if (!(std::isfinite(m.min_dt_) && std::isfinite(m.max_dt_) && m.min_dt_ <= m.max_dt_) ||
      !std::isfinite(m.max_dt_ - m.min_dt_)) {
    r.Fail("non-uniform model: invalid time range [" + Num(m.min_dt_) + ", " + Num(m.max_dt_) +
           "]");
  }
  r.F64Array(m.s0_re_);
  r.F64Array(m.s0_im_);
  r.F64Array(m.s1_re_);
  r.F64Array(m.s1_im_);
  for (size_t k = 0; k < c; ++k) {
    const double m0 = std::hypot(m.s0_re_[k], m.s0_im_[k]);
    const double m1 = std::hypot(m.s1_re_[k], m.s1_im_[k]);
    if (!(m0 <= n + slack) || !(m1 <= m.sum_ + slack)) {
      r.Fail("non-uniform model: candidate " + std::to_string(k) +
             ": sums inconsistent with the sample count (|S0| = " + Num(m0) +
             ", |S1| = " + Num(m1) + ")");
    }
  }
  m.Refit();
  return m;
}

}  // namespace evermap::spectral
